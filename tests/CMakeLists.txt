include(GoogleTest)

# Unit and physics tests (CPU). Every *.cpp under tests/<room>/ joins one executable per
# label so that `ctest -L <label>` selects them.
function(breach_test_exe name label)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${ARGN})
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE breach_core GTest::gtest GTest::gtest_main)
  target_compile_options(${name} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${BREACH_WARNINGS}>)
  # One OpenMP thread per test: ctest -j runs tests side by side, and OpenMP threads that
  # outnumber the cores spin-wait through the many small parallel loops of a 2D scene
  # (20-40 k steps of a few hundred particles ran 5-10x slower with 2 threads per test
  # under ctest -j2 on 2 cores).
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS ${label} ENVIRONMENT OMP_NUM_THREADS=1
    DISCOVERY_TIMEOUT 60)
endfunction()

breach_test_exe(breach_unit_tests unit
  ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/boundaries/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/rheology/*.cpp)
breach_test_exe(breach_validation_tests validation
  ${CMAKE_CURRENT_SOURCE_DIR}/validation/*.cpp)
breach_test_exe(breach_stability_tests stability
  ${CMAKE_CURRENT_SOURCE_DIR}/stability/*.cpp)
# The gpu tests' own kernels (tests/gpu/*.cu) join with the CUDA backend only.
set(BREACH_GPU_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/gpu/*.cpp)
if(BREACH_HAVE_CUDA)
  list(APPEND BREACH_GPU_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/gpu/*.cu)
endif()
breach_test_exe(breach_gpu_tests gpu ${BREACH_GPU_TEST_SOURCES})
if(BREACH_HAVE_CUDA)
  target_compile_options(breach_gpu_tests PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:-std=c++20 --expt-relaxed-constexpr>)
  # As breach_cuda: CMake 3.25 has no CUDA20 dialect flag, so -std=c++20 is passed above.
  set_target_properties(breach_gpu_tests PROPERTIES CUDA_STANDARD_REQUIRED OFF)
endif()

# Command-line tests: the executable itself, as a user calls it.
add_test(NAME cli.version COMMAND breach --version)
# A pass expression overrides the exit code: a sanitizer report (BREACH_SANITIZE) must still
# fail these tests.
set(BREACH_SANITIZER_REPORT "AddressSanitizer|LeakSanitizer|runtime error:")
set_tests_properties(cli.version PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "Breach [0-9]"
  FAIL_REGULAR_EXPRESSION "${BREACH_SANITIZER_REPORT}")

# A bad scene: exit code 2, a message naming file, line and key, and no output directory.
add_test(NAME cli.bad_scene_exits_2_and_writes_nothing
  COMMAND sh -c "rm -rf \"$1\"; $0 run ${CMAKE_CURRENT_SOURCE_DIR}/scene/bad/negative_dp.toml --out \"$1\" 2>\"$1.err\"; rc=$?; cat \"$1.err\"; test $rc -eq 2 && test ! -e \"$1\" && grep -q \"negative_dp.toml:[0-9]*: key 'run.dp'\" \"$1.err\""
          $<TARGET_FILE:breach> ${CMAKE_CURRENT_BINARY_DIR}/cli_bad_scene_out)
set_tests_properties(cli.bad_scene_exits_2_and_writes_nothing PROPERTIES LABELS unit)
# breach rheology: the fit recovers the law behind a generated flow curve; a bad file exits 2.
add_test(NAME cli.rheology_fit_recovers_herschel_bulkley
  COMMAND breach rheology fit ${PROJECT_SOURCE_DIR}/rheology/data/carbopol_hb_generated_flow_curve.csv
          --law herschel-bulkley)
set_tests_properties(cli.rheology_fit_recovers_herschel_bulkley PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "tau_y *= 57\\.1[12][0-9]*.*K *= 15\\.3[45][0-9]*.*n *= 0\\.420"
  FAIL_REGULAR_EXPRESSION "${BREACH_SANITIZER_REPORT}")
add_test(NAME cli.rheology_fit_bad_file_exits_2
  COMMAND sh -c "$0 rheology fit ${CMAKE_CURRENT_SOURCE_DIR}/scene/bad/negative_dp.toml --law bingham; test $? -eq 2"
          $<TARGET_FILE:breach>)
set_tests_properties(cli.rheology_fit_bad_file_exits_2 PROPERTIES LABELS unit)
# breach bench: one benchmark, two timed steps; the row and the CSV appear.
add_test(NAME cli.bench_writes_table_and_csv
  COMMAND sh -c "$0 bench --backend cpu --only dsph_107k --steps 2 --warmup 0 --csv \"$1\" && grep -q '^dsph_107k,[0-9]*,2,' \"$1\""
          $<TARGET_FILE:breach> ${CMAKE_CURRENT_BINARY_DIR}/bench_test.csv)
set_tests_properties(cli.bench_writes_table_and_csv PROPERTIES LABELS unit ENVIRONMENT "BREACH_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
# kill -9 a run part-way, resume it, and compare with an uninterrupted run (issue 4).
add_test(NAME cli.kill_and_resume_is_bitwise
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/kill_and_resume.sh $<TARGET_FILE:breach> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/kill_and_resume)
set_tests_properties(cli.kill_and_resume_is_bitwise PROPERTIES LABELS "unit;stability")
# The scene reader's fuzz target (tests/fuzz/) without libFuzzer: every seed and every saved
# finding replayed once, so the harness builds everywhere and fixed findings stay fixed.
add_executable(breach_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_scene_reader.cpp)
target_compile_definitions(breach_fuzz_replay PRIVATE BREACH_FUZZ_REPLAY_MAIN)
target_link_libraries(breach_fuzz_replay PRIVATE breach_core)
target_compile_options(breach_fuzz_replay PRIVATE ${BREACH_WARNINGS})
add_test(NAME fuzz.replay_scene_reader_corpus
  COMMAND breach_fuzz_replay ${PROJECT_SOURCE_DIR}/cases ${CMAKE_CURRENT_SOURCE_DIR}/scene/bad
          ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions)
set_tests_properties(fuzz.replay_scene_reader_corpus PROPERTIES LABELS unit)
# paper/sweep.sh: every run of the study's settings sweep is a scene that `breach check`
# accepts (the rows are --set overrides of cases/gate3d_carbopol_study.toml).
add_test(NAME cli.paper_sweep_scenes_check
  COMMAND sh -c "CHECK=1 BREACH=$0 bash $1/paper/sweep.sh" $<TARGET_FILE:breach> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.paper_sweep_scenes_check PROPERTIES LABELS unit)
# The paper/ scripts' tests: every number in paper/ comes from a command anyone can rerun. Skipped
# (77) where no Python at hand (CMake's, /usr/bin/python3, python3) has numpy and matplotlib.
# The Python-backed tests run through tests/with_python.sh: the first interpreter with the
# modules they import, or ctest's "skipped" (77) when none has them.
find_package(Python3 COMPONENTS Interpreter QUIET)
set(BREACH_PYTHON "${Python3_EXECUTABLE}")
if(NOT BREACH_PYTHON)
  set(BREACH_PYTHON python3)
endif()
# paper/figures.sh regenerates every committed report under paper/results (the settings sweeps,
# the gate release study in 3D and 2D, its resolution tables) from the committed runs: every
# .md and .csv must come back to the byte, and none may be left out of the script.
add_test(NAME paper.figures_regenerate
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/with_python.sh ${BREACH_PYTHON} "numpy, matplotlib" ${PROJECT_SOURCE_DIR}
          bash paper/test_figures.sh ${CMAKE_CURRENT_BINARY_DIR}/paper_figures)
set_tests_properties(paper.figures_regenerate PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
# validation/scripts/ko_context_figures.sh remakes session 36's Koshizuka & Oka report (the front
# against five reference series, 24 runs on the CPU, an H200 and an H100) from its committed runs: the .md
# and .csv must come back to the byte.
add_test(NAME validation.ko_context_report_regenerates
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/with_python.sh ${BREACH_PYTHON} "numpy, matplotlib, tomllib" ${PROJECT_SOURCE_DIR}
          sh -c "rm -rf $1 && bash validation/scripts/ko_context_figures.sh $1 && \
                 for f in ko_context.md ko_context.csv; do cmp validation/results/cpu-2026-12-25-s36/$f $1/$f || exit 1; done"
          _ ${CMAKE_CURRENT_BINARY_DIR}/ko_context_report)
set_tests_properties(validation.ko_context_report_regenerates PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
# validation/scripts/ko_front_figures.sh remakes session 37's measured-series table of the boundary
# comparison (the Koshizuka & Oka front behind each module, 43 runs on the CPU and an H200) from its
# committed runs: the .md and .csv must come back to the byte, and validation/boundaries.md must
# hold the table as it is (validation/scripts/test_ko_front.sh).
add_test(NAME validation.ko_front_report_regenerates
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/with_python.sh ${BREACH_PYTHON} "numpy, matplotlib, tomllib" ${PROJECT_SOURCE_DIR}
          bash validation/scripts/test_ko_front.sh ${CMAKE_CURRENT_BINARY_DIR}/ko_front_report)
set_tests_properties(validation.ko_front_report_regenerates PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
# validation/scripts/swe_bed_friction.py, session 37's shallow-water estimate of a smooth bed's
# friction on the dam-break front (validation/results/cpu-2026-12-25-s37/swe_bed_friction.md), must
# come back to the byte (about 40 s).
add_test(NAME validation.swe_bed_friction_regenerates
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/with_python.sh ${BREACH_PYTHON} "numpy, matplotlib, tomllib" ${PROJECT_SOURCE_DIR}
          sh -c "\"$PYTHON\" validation/scripts/swe_bed_friction.py --out $1 > /dev/null && \
                 cmp validation/results/cpu-2026-12-25-s37/swe_bed_friction.md $1"
          _ ${CMAKE_CURRENT_BINARY_DIR}/swe_bed_friction.md)
set_tests_properties(validation.swe_bed_friction_regenerates PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
# Session 38's wall-shear table (validation/results/gpu-2026-12-25-s38/ko_wall_shear.md, .csv) must
# come back to the byte from the committed runs (validation/scripts/ko_wall_shear_figures.sh).
add_test(NAME validation.ko_wall_shear_report_regenerates
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/with_python.sh ${BREACH_PYTHON} "numpy, matplotlib, tomllib" ${PROJECT_SOURCE_DIR}
          sh -c "rm -rf $1 && PYTHON=\"$PYTHON\" bash validation/scripts/ko_wall_shear_figures.sh $1 && \
                 cmp validation/results/gpu-2026-12-25-s38/ko_wall_shear.md $1/ko_wall_shear.md && \
                 cmp validation/results/gpu-2026-12-25-s38/ko_wall_shear.csv $1/ko_wall_shear.csv"
          _ ${CMAKE_CURRENT_BINARY_DIR}/ko_wall_shear)
set_tests_properties(validation.ko_wall_shear_report_regenerates PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
# paper/gate_release.py splits a tip's lag into the gate's share and the channel's: on made-up
# runs, a delayed release goes to the first and a braked tip to the second, and a resumed run's
# wall time is estimated for the whole run.
add_test(NAME paper.gate_release_splits_a_delay_and_a_brake
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/with_python.sh ${BREACH_PYTHON} "numpy, matplotlib" ${PROJECT_SOURCE_DIR}
          sh -c "\"$PYTHON\" paper/test_gate_release.py")
set_tests_properties(paper.gate_release_splits_a_delay_and_a_brake PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
# A one-step smoke run of every scene in cases/ (STYLE.md 15c).
file(GLOB BREACH_CASES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/*.toml)
foreach(case ${BREACH_CASES})
  get_filename_component(case_name ${case} NAME_WE)
  add_test(NAME smoke.${case_name}
    COMMAND breach run ${case} --backend cpu --out ${CMAKE_CURRENT_BINARY_DIR}/smoke/${case_name}
            --set run.max_steps=2)
  set_tests_properties(smoke.${case_name} PROPERTIES LABELS unit)
endforeach()

if(BREACH_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
