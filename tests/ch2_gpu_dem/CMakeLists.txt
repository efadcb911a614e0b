# Chapter 2 tests.
#  - chapter: the quick mode of every case runs under --strict (exit 3 if a validation row FAILs),
#    then figures/plot.py turns the run into PNG figures;
#  - viz: ParaView (pvbatch) opens and renders the showcase particle series;
#  - unit-level program checks (bad input, restart) as GoogleTest.
set(CH2_RUNS ${CMAKE_BINARY_DIR}/test-runs/ch2)
foreach(case die2d_6000 die2d_60000 die3d_20000)
  add_test(NAME ch2.quick.${case}
           COMMAND ch2_gpu_dem --case ${case} --quick --strict --overwrite --sim cpu-mt --threads 2
                   --out ${CH2_RUNS}/${case}-quick)
  set_tests_properties(ch2.quick.${case} PROPERTIES LABELS chapter FIXTURES_SETUP ch2_${case}
                       TIMEOUT 1800)
  add_test(NAME ch2.figures.${case}
           COMMAND ${PFDEM_PYTHON} ${CMAKE_SOURCE_DIR}/ch2_gpu_dem/figures/plot.py ${CH2_RUNS}/${case}-quick)
  set_tests_properties(ch2.figures.${case} PROPERTIES LABELS chapter FIXTURES_REQUIRED ch2_${case})
endforeach()

add_test(NAME ch2.viz.showcase_pvd
         COMMAND ${CMAKE_SOURCE_DIR}/tests/scripts/pvbatch_or_skip.sh
                 ${CMAKE_SOURCE_DIR}/tests/scripts/render_pvd.py
                 ${CH2_RUNS}/die2d_6000-quick/vtk/particles.pvd
                 ${CH2_RUNS}/die2d_6000-quick/figures/paraview_particles.png --color-by type)
set_tests_properties(ch2.viz.showcase_pvd PROPERTIES LABELS viz FIXTURES_REQUIRED ch2_die2d_6000
                     SKIP_RETURN_CODE 77 RESOURCE_LOCK xvfb)

add_executable(ch2_program_test program_test.cpp)
target_link_libraries(ch2_program_test PRIVATE pfdem::common GTest::gtest_main)
target_compile_definitions(ch2_program_test PRIVATE
  CH2_EXECUTABLE="$<TARGET_FILE:ch2_gpu_dem>" CH2_SCRATCH="${CMAKE_BINARY_DIR}/test-runs/ch2-program")
add_dependencies(ch2_program_test ch2_gpu_dem)
pfdem_set_warnings(ch2_program_test)
gtest_discover_tests(ch2_program_test PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The layout of the GPU's touching masks (host and device code, tested here).
add_executable(ch2_touching_mask_test touching_mask_test.cpp)
target_link_libraries(ch2_touching_mask_test PRIVATE pfdem::common GTest::gtest_main)
target_include_directories(ch2_touching_mask_test PRIVATE ${CMAKE_SOURCE_DIR}/ch2_gpu_dem)
pfdem_set_warnings(ch2_touching_mask_test)
gtest_discover_tests(ch2_touching_mask_test PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# GPU tests (label gpu): CPU vs GPU agreement, energy and restart of the `gpu` simulator. They are
# built everywhere and skip with the reason where no GPU (or no CUDA build) is present.
add_executable(ch2_gpu_agreement_test gpu/gpu_agreement_test.cpp)
target_link_libraries(ch2_gpu_agreement_test PRIVATE pfdem_ch2 GTest::gtest_main)
pfdem_set_warnings(ch2_gpu_agreement_test)
gtest_discover_tests(ch2_gpu_agreement_test PROPERTIES LABELS gpu DISCOVERY_TIMEOUT 60)

# The Nsight Compute summary (benchmarks/ncu_summary.py) reproduces the committed H100 table of the
# packed die2d_60000 step (docs/benchmarks.md, 2026-12-22) from the raw ncu CSV.
add_test(NAME ch2.ncu_summary
         COMMAND ${PFDEM_PYTHON} ${CMAKE_SOURCE_DIR}/benchmarks/ncu_summary.py
                 ${CMAKE_SOURCE_DIR}/docs/gpu/h100_ncu_die2d_60000_2026-12-22.csv.gz)
set_tests_properties(ch2.ncu_summary PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "`contact_forces` \\| 2431 \\| 5 \\| 83\\.6 µs \\| 0\\.33 \\(10 %\\)")

# The stall summary (benchmarks/ncu_stalls.py) reproduces the committed H100 reading of the
# load-first contact kernel (docs/gpu/h100_stalls_2026-12-22.txt): 14.13 warp cycles an issued
# instruction waiting on loads, and the instruction that waits most.
add_test(NAME ch2.ncu_stalls
         COMMAND ${PFDEM_PYTHON} ${CMAKE_SOURCE_DIR}/benchmarks/ncu_stalls.py
                 ${CMAKE_SOURCE_DIR}/docs/gpu/h100_stalls_2026-12-22_die2d_60000_contact_forces_new_source.csv.gz
                 ${CMAKE_SOURCE_DIR}/docs/gpu/h100_stalls_2026-12-22_die2d_60000_contact_forces_new_raw.csv.gz
                 --top 3)
set_tests_properties(ch2.ncu_stalls PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "long_scoreboard +14\\.13.*15\\.4 %  #1063 ")
