# ch3_dns_dem — staggered DNS of the turbulent square duct (thesis ch. 3).
# pfdem_ch3: the solver core (grid, operators, Poisson, time integration, statistics), linked by
# the tests and the executable; output.cpp and main.cpp need pfdem's io module.
if(FFTW3_FOUND)
  set(PFDEM_CH3_FFTW PkgConfig::FFTW3)
  # Debian ships no fftw3_threads.pc, so pkg_check_modules(FFTW3_THREADS) fails there; the library
  # itself sits next to libfftw3.
  if(FFTW3_THREADS_FOUND)
    set(PFDEM_CH3_FFTW_THREADS PkgConfig::FFTW3_THREADS)
  else()
    find_library(PFDEM_CH3_FFTW_THREADS NAMES fftw3_threads HINTS ${FFTW3_LIBRARY_DIRS})
  endif()
else()
  # The GPU machine has no FFTW (DESIGN §2): scripts/vendor_headers.sh copies fftw3.h and the
  # shared libraries into third_party/include and third_party/lib.
  find_path(PFDEM_CH3_FFTW_INCLUDE fftw3.h HINTS ${PFDEM_THIRD_PARTY_DIR} NO_DEFAULT_PATH)
  find_library(PFDEM_CH3_FFTW NAMES fftw3 HINTS ${PFDEM_THIRD_PARTY_DIR}/../lib NO_DEFAULT_PATH)
  find_library(PFDEM_CH3_FFTW_THREADS NAMES fftw3_threads HINTS ${PFDEM_THIRD_PARTY_DIR}/../lib
               NO_DEFAULT_PATH)
  if(NOT PFDEM_CH3_FFTW_INCLUDE OR NOT PFDEM_CH3_FFTW)
    message(WARNING "ch3_dns_dem needs FFTW3 (libfftw3-dev or scripts/vendor_headers.sh): chapter skipped")
    return()
  endif()
endif()
if(NOT PFDEM_CH3_FFTW_THREADS)
  message(WARNING "ch3_dns_dem needs libfftw3_threads (libfftw3-dev): chapter skipped")
  return()
endif()

file(GLOB PFDEM_CH3_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER PFDEM_CH3_SOURCES EXCLUDE REGEX "/output\\.cpp$")
add_library(pfdem_ch3 STATIC ${PFDEM_CH3_SOURCES})
target_include_directories(pfdem_ch3 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pfdem_ch3 PUBLIC pfdem::common ${PFDEM_CH3_FFTW_THREADS} ${PFDEM_CH3_FFTW})
if(PFDEM_CH3_FFTW_INCLUDE)
  target_include_directories(pfdem_ch3 SYSTEM PUBLIC ${PFDEM_CH3_FFTW_INCLUDE})
endif()
pfdem_set_warnings(pfdem_ch3)
# The GPU solver (src/gpu, `--device gpu`) only when CMake found nvcc (cmake/dependencies.cmake);
# otherwise `--device gpu` exits 2 saying the build has no CUDA.
if(PFDEM_HAVE_CUDA)
  find_package(CUDAToolkit REQUIRED)
  target_sources(pfdem_ch3 PRIVATE src/gpu/gpu_dns.cu)
  target_link_libraries(pfdem_ch3 PUBLIC CUDA::cudart CUDA::cufft)
  # No fused multiply-add contraction: the device rounds every operation as the host does, so the
  # shared point functions give the CPU's values (tests/ch3_dns_dem/gpu: 1e-12 after 10 steps).
  target_compile_options(pfdem_ch3 PRIVATE
    $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr -lineinfo --fmad=false>)
  target_compile_definitions(pfdem_ch3 PUBLIC PFDEM_HAVE_CUDA=1)
else()
  target_sources(pfdem_ch3 PRIVATE src/gpu/gpu_dns_unavailable.cpp)
endif()

# The executable needs the io module of common (VTK/CSV writers, run folder).
if(EXISTS ${CMAKE_SOURCE_DIR}/common/src/io)
  add_executable(ch3_dns_dem main.cpp src/output.cpp)
  target_link_libraries(ch3_dns_dem PRIVATE pfdem_ch3)
  target_compile_definitions(ch3_dns_dem PRIVATE
    PFDEM_CH3_CASES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/cases")
  pfdem_set_warnings(ch3_dns_dem)
  set(PFDEM_CH3_HAVE_EXECUTABLE ON PARENT_SCOPE)
else()
  message(STATUS "ch3_dns_dem: common/src/io not present yet, building the solver library only")
endif()

# Speed: ch3_dns_bench times one DNS step (and its parts) on a given grid.
add_executable(ch3_dns_bench bench/step_bench.cpp)
target_link_libraries(ch3_dns_bench PRIVATE pfdem_ch3)
pfdem_set_warnings(ch3_dns_bench)
