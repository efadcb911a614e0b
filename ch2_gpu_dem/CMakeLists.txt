# ch2_gpu_dem: die filling on the CPU (serial and threaded) and on the GPU (CUDA), thesis chapter 2.
file(GLOB CH2_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(pfdem_ch2 STATIC ${CH2_SOURCES})
target_link_libraries(pfdem_ch2 PUBLIC pfdem::common)
target_include_directories(pfdem_ch2 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
pfdem_set_warnings(pfdem_ch2)
# The GPU simulator (src/gpu) only when CMake found nvcc (cmake/dependencies.cmake); otherwise
# `--sim gpu` exits 2 saying the build has no CUDA.
if(PFDEM_HAVE_CUDA)
  find_package(CUDAToolkit REQUIRED)
  target_sources(pfdem_ch2 PRIVATE src/gpu/gpu_dem.cu)
  target_link_libraries(pfdem_ch2 PUBLIC CUDA::cudart)
  # constexpr std:: helpers (std::clamp, std::min) in the shared host/device laws; 20012: Eigen's
  # defaulted __host__ __device__ members.
  target_compile_options(pfdem_ch2 PRIVATE
    $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr -diag-suppress=20012 -lineinfo
    # No fused multiply-add contraction: the device then rounds every operation as the host
    # does, and cpu and gpu runs agree bit for bit (tests/ch2_gpu_dem/gpu). With contraction the
    # 3D step was 2 % faster, but positions were 1e-5 apart after 100 steps (session 20).
    --fmad=false>)
  target_compile_definitions(pfdem_ch2 PUBLIC PFDEM_HAVE_CUDA=1)
else()
  target_sources(pfdem_ch2 PRIVATE src/gpu/gpu_dem_unavailable.cpp)
endif()

add_executable(ch2_gpu_dem main.cpp)
target_link_libraries(ch2_gpu_dem PRIVATE pfdem_ch2)
target_compile_definitions(ch2_gpu_dem PRIVATE PFDEM_CASES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/cases")
pfdem_set_warnings(ch2_gpu_dem)
