# Tests are discovered by name: tests/unit/<lib>/test_*.cpp form one GoogleTest program per
# library (test_<lib>), tests/cli/*.cases list bad-input cases for the tools and tests/cli/*.warnings
# the warnings of runs that succeed.
file(GLOB unit_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(dir ${unit_dirs})
  if(IS_DIRECTORY ${dir})
    get_filename_component(lib ${dir} NAME)
    file(GLOB sources CONFIGURE_DEPENDS ${dir}/test_*.cpp)
    if(sources)
      add_executable(test_${lib} ${sources})
      target_link_libraries(test_${lib} PRIVATE GTest::gtest_main tbc_${lib})
      if(EXISTS ${dir}/CMakeLists.txt)
        include(${dir}/CMakeLists.txt)  # extra links of this library's tests
      endif()
      target_compile_definitions(test_${lib} PRIVATE TBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                     TBC_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
      gtest_discover_tests(test_${lib} TEST_PREFIX "${lib}." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
    endif()
  endif()
endforeach()

# Command-line cases, one a line of tests/cli/<tool>.cases (bad input) or tests/cli/<tool>.warnings
# (a successful run's warnings):
#   name | expected message substring | arguments [| setup shell command]   (run from a scratch directory)
# A .cases case passes when the tool exits non-zero, prints the substring on stderr, leaves nothing in
# the scratch directory besides the inputs it was given and leaves those byte-identical. A .warnings
# case passes when the tool exits 0 and prints the substring on stderr (a leading '!': does not
# print the rest), its inputs byte-identical (tests/cli/run_case.sh, mode warns); it is named
# cli.<tool>.warns.<name>.
function(add_cli_cases case_file mode prefix)
  get_filename_component(tool ${case_file} NAME_WE)
  file(READ ${case_file} content)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${case_file})  # an edited case re-runs CMake
  string(REPLACE ";" "<semicolon>" content "${content}")  # keep ';' in messages out of CMake lists
  string(REPLACE "\n" ";" lines "${content}")
  foreach(line ${lines})
    if(line MATCHES "^#" OR line STREQUAL "")
      continue()
    endif()
    if(NOT line MATCHES "^([^|]*)\\|([^|]*)\\|([^|]*)(\\|(.*))?$")
      message(FATAL_ERROR "${case_file}: bad case line: ${line}")
    endif()
    string(STRIP "${CMAKE_MATCH_1}" name)
    string(STRIP "${CMAKE_MATCH_2}" expected)
    string(STRIP "${CMAKE_MATCH_3}" args)
    string(STRIP "${CMAKE_MATCH_5}" setup)
    # (run_case.sh turns <semicolon> back into ';': CTest would split the argument on it.)
    add_test(NAME cli.${tool}.${prefix}${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_case.sh $<TARGET_FILE:${tool}>
                     ${CMAKE_CURRENT_SOURCE_DIR}/cli/inputs "${expected}" "${args}" "${setup}" ${mode})
    set_tests_properties(cli.${tool}.${prefix}${name} PROPERTIES LABELS cli)
  endforeach()
endfunction()
file(GLOB case_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cases)
foreach(case_file ${case_files})
  add_cli_cases(${case_file} fails "")
endforeach()
file(GLOB warning_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.warnings)
foreach(warning_file ${warning_files})
  add_cli_cases(${warning_file} warns "warns.")
endforeach()

# A run's outputs are published together or not at all (tests/cli/partial_outputs.sh): a write or
# rename made to fail late in a run by the LD_PRELOAD shim fail_io.c leaves none of them behind.
# Not in the sanitizer build: AddressSanitizer's runtime must be the first library loaded, ahead
# of any LD_PRELOAD, so the shim cannot go first there; the Release pass runs it.
if(NOT TBC_SANITIZE)
  add_library(fail_io MODULE cli/fail_io.c)
  target_link_libraries(fail_io PRIVATE ${CMAKE_DL_LIBS})
  add_test(NAME cli.partial_outputs
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/partial_outputs.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                   ${CMAKE_CURRENT_SOURCE_DIR}/cli/inputs $<TARGET_FILE:fail_io>)
  set_tests_properties(cli.partial_outputs PROPERTIES LABELS cli TIMEOUT 300)
endif()

# The main job end to end, reduced (pipelines/tbc reference-cell, 1500 discs, 10 min dwell; about
# 15 s on one core): report.json keeps the keys scripts rely on (tests/pipeline/check_report.cpp).
add_executable(check_report pipeline/check_report.cpp)
target_link_libraries(check_report PRIVATE nlohmann_json::nlohmann_json)
add_test(NAME pipeline.tbc.reference_cell_small
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/tbc_small.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} $<TARGET_FILE:check_report>)
set_tests_properties(pipeline.tbc.reference_cell_small PROPERTIES LABELS pipeline TIMEOUT 300
                     RESOURCE_LOCK pipelines_tbc_out)

# The main job under make -j (tests/pipeline/tbc_parallel.sh: the reduced cell with -j1 and -j4 from
# clean: the same files, report.json values and results.h5; a second make runs nothing).
add_test(NAME pipeline.tbc.parallel_make
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/tbc_parallel.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(pipeline.tbc.parallel_make PROPERTIES LABELS pipeline TIMEOUT 300
                     RESOURCE_LOCK pipelines_tbc_out)

# fem-compare reduced (tests/pipeline/tbc_fem_table.sh: 2000 discs, elastic, both planes, against a
# coarse FEM run here): the table of post fem-table and the top-coat probes within 5 %.
add_test(NAME pipeline.tbc.fem_table_small
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/tbc_fem_table.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${CMAKE_CURRENT_BINARY_DIR}/fem_table_small)
set_tests_properties(pipeline.tbc.fem_table_small PROPERTIES LABELS pipeline TIMEOUT 300
                     RESOURCE_LOCK pipelines_tbc_out)

# The SEM entry on a real image, reduced (tests/pipeline/tbc_sem_real.sh: 4000 discs, 10 min dwell,
# thermal expansion): probes sized by the packing's discs hold discs; skipped where
# ../shared/data/sem is absent.
add_test(NAME pipeline.tbc.sem_real_small
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/tbc_sem_real.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} $<TARGET_FILE:check_report>)
set_tests_properties(pipeline.tbc.sem_real_small PROPERTIES LABELS pipeline TIMEOUT 300 SKIP_RETURN_CODE 77
                     RESOURCE_LOCK pipelines_tbc_out)

# Physical checks of the main job on a reduced cell (issue 7; tests/pipeline/tbc_physics.sh): zero
# stress at D without creep, relaxation at C and residual stress at D with creep (plane stress and
# strain), symmetry about x = 6 um, particle-size convergence at A within the probe scatter.
add_executable(check_physics pipeline/check_physics.cpp)
target_link_libraries(check_physics PRIVATE tbc_io nlohmann_json::nlohmann_json)
add_test(NAME pipeline.tbc.physical_checks
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/tbc_physics.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} $<TARGET_FILE:check_physics>)
set_tests_properties(pipeline.tbc.physical_checks PROPERTIES LABELS pipeline TIMEOUT 900
                     RESOURCE_LOCK pipelines_tbc_out)

# Crashes and restarts lose nothing (issue 9; tests/pipeline/checkpoint_kill.sh): SIGKILL at random
# moments and resumes give bit-identical results to an uninterrupted run; spooled frames stay
# readable; SIGTERM checkpoints and exits 143. About 20 s on one core.
add_executable(compare_results pipeline/compare_results.cpp)
target_link_libraries(compare_results PRIVATE tbc_io)
add_test(NAME pipeline.checkpoint.kill_and_resume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/checkpoint_kill.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} $<TARGET_FILE:compare_results>)
set_tests_properties(pipeline.checkpoint.kill_and_resume PROPERTIES LABELS pipeline TIMEOUT 300
                     RESOURCE_LOCK pipelines_tbc_out)

# The accuracy study's seed-ensemble arithmetic (issue 8; pipelines/studies/accuracy/ensemble.sh and
# errors.awk) on made-up runs with a known answer: means, errors against the finest ensemble and
# against the extrapolation, a missing run named. Under a second.
add_test(NAME pipeline.accuracy.ensemble_arithmetic
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/accuracy_ensemble.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(pipeline.accuracy.ensemble_arithmetic PROPERTIES LABELS pipeline TIMEOUT 60)

# Labels `quick` and `long` partition the suite (fuzz targets aside): `ctest -L quick` is the
# edit-compile-test loop (docs/testing.md), `ctest -L long` the pipeline tests and the unit tests
# that tests/long_tests.cmake names. LABELS append, so the unit/cli/pipeline labels stay. Keep this
# block last: it labels the tests added above.
get_property(tbc_tests DIRECTORY PROPERTY TESTS)
foreach(test ${tbc_tests})
  if(test MATCHES "^pipeline\\.")
    set_property(TEST ${test} APPEND PROPERTY LABELS long)
  else()
    set_property(TEST ${test} APPEND PROPERTY LABELS quick)
  endif()
endforeach()
set(tbc_unit_test_libs "")
foreach(dir ${unit_dirs})
  get_filename_component(lib ${dir} NAME)
  list(APPEND tbc_unit_test_libs ${lib})
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/test_labels.cmake
     "set(tbc_unit_test_libs ${tbc_unit_test_libs})\ninclude(${CMAKE_CURRENT_SOURCE_DIR}/long_tests.cmake)\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/test_labels.cmake)
