# Dependencies as DESIGN §2 says. Eigen, toml++ and CLI11 are used header-only so that the GPU
# machine (no package registry) can build from third_party/include.
find_package(Eigen3 3.4 NO_MODULE QUIET)
if(NOT TARGET Eigen3::Eigen)
  if(EXISTS "${PFDEM_THIRD_PARTY_DIR}/eigen3/Eigen/Core")
    add_library(Eigen3::Eigen INTERFACE IMPORTED)
    target_include_directories(Eigen3::Eigen INTERFACE "${PFDEM_THIRD_PARTY_DIR}/eigen3")
  else()
    message(FATAL_ERROR "Eigen 3.4 not found: run scripts/setup.sh (installs libeigen3-dev)")
  endif()
endif()

find_path(PFDEM_TOMLPP_INCLUDE toml++/toml.h HINTS "${PFDEM_THIRD_PARTY_DIR}")
find_path(PFDEM_CLI11_INCLUDE CLI/CLI.hpp HINTS "${PFDEM_THIRD_PARTY_DIR}")
if(NOT PFDEM_TOMLPP_INCLUDE OR NOT PFDEM_CLI11_INCLUDE)
  message(FATAL_ERROR "toml++ or CLI11 headers not found: run scripts/setup.sh "
                      "(libtomlplusplus-dev, libcli11-dev) or scripts/vendor_headers.sh")
endif()

find_package(Threads REQUIRED)
find_package(GSL QUIET)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(FFTW3 IMPORTED_TARGET fftw3)
  pkg_check_modules(FFTW3_THREADS IMPORTED_TARGET fftw3_threads)
endif()

if(PFDEM_BUILD_TESTS)
  find_package(GTest QUIET)
  # No installed GoogleTest (the GPU machine): build the sources that scripts/vendor_headers.sh
  # copied from /usr/src/googletest.
  set(PFDEM_GTEST_SOURCE "${PFDEM_THIRD_PARTY_DIR}/../googletest")
  if(NOT TARGET GTest::gtest_main AND EXISTS "${PFDEM_GTEST_SOURCE}/CMakeLists.txt")
    set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
    set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
    add_subdirectory("${PFDEM_GTEST_SOURCE}" "${CMAKE_BINARY_DIR}/googletest" EXCLUDE_FROM_ALL)
    if(NOT TARGET GTest::gtest_main)  # googletest ≥ 1.11 defines these aliases itself
      add_library(GTest::gtest ALIAS gtest)
      add_library(GTest::gtest_main ALIAS gtest_main)
    endif()
  endif()
  if(NOT TARGET GTest::gtest_main)
    message(FATAL_ERROR "GoogleTest not found: run scripts/setup.sh (libgtest-dev) or "
                        "scripts/vendor_headers.sh, or configure with -DPFDEM_BUILD_TESTS=OFF")
  endif()
endif()
if(PFDEM_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
endif()

# CUDA only when a CUDA compiler is found (DESIGN §2): H100 = sm_90, plus PTX for newer GPUs.
include(CheckLanguage)
check_language(CUDA)
if(CMAKE_CUDA_COMPILER)
  # Set before enable_language, which otherwise caches nvcc's own default (52 up to CUDA 12, 75
  # in CUDA 13, which an H100 can run only by JIT-compiling its PTX); a choice made with
  # -DCMAKE_CUDA_ARCHITECTURES=… or the CUDAARCHS environment variable is kept.
  if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES AND NOT DEFINED ENV{CUDAARCHS})
    set(CMAKE_CUDA_ARCHITECTURES "90-real;90-virtual" CACHE STRING "CUDA architectures (H100 = 90, plus PTX)")
  endif()
  enable_language(CUDA)
  set(CMAKE_CUDA_STANDARD 20)
  set(CMAKE_CUDA_STANDARD_REQUIRED ON)
  # CMake 3.25 does not know nvcc 13's C++20 flag; without these, generation fails.
  if(NOT CMAKE_CUDA20_STANDARD_COMPILE_OPTION)
    set(CMAKE_CUDA20_STANDARD_COMPILE_OPTION "-std=c++20")
    set(CMAKE_CUDA20_EXTENSION_COMPILE_OPTION "-std=c++20")
  endif()
  set(PFDEM_HAVE_CUDA ON)
else()
  set(PFDEM_HAVE_CUDA OFF)
endif()
message(STATUS "pfdem: CUDA ${PFDEM_HAVE_CUDA}, GSL ${GSL_FOUND}, FFTW ${FFTW3_FOUND}, "
               "benchmark ${benchmark_FOUND}")

# Python for figures/plot.py: Debian's python3 has matplotlib and numpy (python3-matplotlib,
# python3-numpy); a pyenv python3 earlier on PATH may not, so /usr/bin comes first.
find_program(PFDEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(PFDEM_PYTHON python3)
