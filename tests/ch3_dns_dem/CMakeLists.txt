# ch3_dns_dem tests: solver verification (label unit) and a quick run of each case (label chapter),
# then figures/plot.py on both run folders.
if(NOT TARGET pfdem_ch3)
  return()
endif()
pfdem_add_test_dir(. unit LIBS pfdem_ch3)

if(PFDEM_CH3_HAVE_EXECUTABLE)
  set(runs ${CMAKE_BINARY_DIR}/test_runs/ch3_dns_dem)
  foreach(case mms duct_single_phase)
    # One thread: on the coarse quick grids thread start-up costs more than it saves.
    add_test(NAME ch3_dns_dem.${case}.quick
             COMMAND $<TARGET_FILE:ch3_dns_dem> --case ${case} --quick --strict --overwrite
                     --threads 1 --out ${runs}/${case})
    set_tests_properties(ch3_dns_dem.${case}.quick PROPERTIES LABELS chapter TIMEOUT 600
                         FIXTURES_SETUP ch3_runs)
  endforeach()
  if(PFDEM_PYTHON)
    add_test(NAME ch3_dns_dem.plot
             COMMAND ${PFDEM_PYTHON} ${CMAKE_SOURCE_DIR}/ch3_dns_dem/figures/plot.py
                     ${runs}/mms ${runs}/duct_single_phase)
    set_tests_properties(ch3_dns_dem.plot PROPERTIES LABELS chapter FIXTURES_REQUIRED ch3_runs)
  endif()
endif()

# GPU tests (label gpu): cuFFT Poisson vs FFTW, ten steps CPU vs GPU. Built everywhere; they skip
# with the reason where no GPU (or no CUDA build) is present.
add_executable(ch3_gpu_agreement_test gpu/gpu_agreement_test.cpp)
target_link_libraries(ch3_gpu_agreement_test PRIVATE pfdem_ch3 GTest::gtest_main)
pfdem_set_warnings(ch3_gpu_agreement_test)
gtest_discover_tests(ch3_gpu_agreement_test PROPERTIES LABELS gpu DISCOVERY_TIMEOUT 60)
