# Chapter 5 tests.
#  - chapter: the quick mode of every case runs (not --strict: some rows honestly FAIL against the
#    thesis, see ch5_pibm/README.md), then figures/plot.py turns it into PNG figures;
#  - program checks as GoogleTest (label chapter: they run the solver): Stokes' law for
#    h/d_p = 2 and 4, the momentum balance of the coupling, a particle at rest staying at rest,
#    bad input exiting 2, the output columns, and a restarted sediment_3d quick run being
#    bit-identical to the uninterrupted one.
set(CH5_RUNS ${CMAKE_BINARY_DIR}/test-runs/ch5)
# matplotlib/numpy come from Debian's python3 (a pyenv python3 on PATH may lack them).
find_program(PFDEM_CH5_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(PFDEM_CH5_PYTHON python3)
foreach(case single_particle sediment_2d sediment_3d porosity cost_scaling hybrid_obstacles)
  add_test(NAME ch5.quick.${case}
           COMMAND ch5_pibm --case ${case} --quick --overwrite --threads 1 --out ${CH5_RUNS}/${case}-quick)
  set_tests_properties(ch5.quick.${case} PROPERTIES LABELS chapter FIXTURES_SETUP ch5_${case} TIMEOUT 600)
  add_test(NAME ch5.figures.${case}
           COMMAND ${PFDEM_CH5_PYTHON} ${CMAKE_SOURCE_DIR}/ch5_pibm/figures/plot.py ${CH5_RUNS}/${case}-quick)
  set_tests_properties(ch5.figures.${case} PROPERTIES LABELS chapter FIXTURES_REQUIRED ch5_${case})
endforeach()

add_executable(ch5_program_test program_test.cpp)
target_link_libraries(ch5_program_test PRIVATE pfdem::common GTest::gtest_main)
target_compile_definitions(ch5_program_test PRIVATE
  CH5_EXECUTABLE="$<TARGET_FILE:ch5_pibm>" CH5_RUNS="${CH5_RUNS}"
  CH5_SCRATCH="${CMAKE_BINARY_DIR}/test-runs/ch5-program")
add_dependencies(ch5_program_test ch5_pibm)
pfdem_set_warnings(ch5_program_test)
gtest_discover_tests(ch5_program_test PROPERTIES LABELS chapter DISCOVERY_TIMEOUT 60)
