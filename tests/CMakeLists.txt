# Catch2 tests, one file per unit, mirroring the modules; oracles live in tests/support.
add_library(ics_test_support STATIC support/oracle.cpp support/hp_oracle.cpp support/flood_cage.cpp support/path_check.cpp
            support/reference_scenes.cpp support/one_step.cpp)
target_include_directories(ics_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(ics_test_support PUBLIC ics::kernel ics::io quadmath)

# Per test case; the sanitizer build (make test-sanitize) runs 20-30 times slower and raises it.
set(ICS_TEST_TIMEOUT 300 CACHE STRING "Timeout of each Catch2 test case, seconds")
function(ics_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ics_test_support ics::kernel ics::io Catch2::Catch2WithMain)
  # -w NoTests: a test whose name the filter does not match fails instead of passing with nothing
  # run (two names with ';' were split by CMake into lists and never ran).
  catch_discover_tests(${name} EXTRA_ARGS -w NoTests PROPERTIES TIMEOUT ${ICS_TEST_TIMEOUT})
endfunction()

ics_test(test_kernel
  kernel/test_polynomial.cpp
  kernel/test_harmonic.cpp
  kernel/test_scene.cpp
  kernel/test_cage.cpp
  kernel/test_max_ics.cpp
  kernel/test_complete_notes.cpp
  kernel/test_complete.cpp
  kernel/test_escape.cpp
  kernel/test_offset_solver.cpp
  kernel/test_jam_bound.cpp)
# The offset solver's internals (kernel/src/complete_internal.hpp).
target_include_directories(test_kernel PRIVATE ${PROJECT_SOURCE_DIR}/kernel/src)
ics_test(test_io io/test_number.cpp io/test_scene_io.cpp io/test_hostile.cpp)
ics_test(test_planner planner/test_grasp.cpp planner/test_plan.cpp planner/test_approach.cpp planner/test_frame.cpp
  planner/test_plan_check.cpp)
target_link_libraries(test_planner PRIVATE ics::planner)
ics_test(test_certify certify/test_certify.cpp certify/test_soundness.cpp certify/test_plan_family.cpp
  certify/test_complete_certify.cpp certify/test_squeeze_check.cpp certify/test_squeeze_event.cpp)
target_link_libraries(test_certify PRIVATE ics::planner ics::certify gmpxx gmp)  # GMP: the tests' own exact arithmetic
target_compile_definitions(test_certify PRIVATE ICS_TEST_CASES="${CMAKE_CURRENT_SOURCE_DIR}/certify/cases")
ics_test(test_pipeline pipeline/test_certified_plan.cpp)
target_link_libraries(test_pipeline PRIVATE ics::pipeline)
target_compile_definitions(test_pipeline PRIVATE ICS_TEST_CASES="${CMAKE_CURRENT_SOURCE_DIR}/pipeline/cases")
# The filter's internals (certify/src): CGAL's flags (-frounding-math) and headers, as in ics::certify.
ics_test(test_certify_filter certify/test_bernstein.cpp)
target_link_libraries(test_certify_filter PRIVATE ics::certify CGAL::CGAL ${MPFI_LIBRARY})

add_test(NAME cli_bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.sh $<TARGET_FILE:ics>
         ${CMAKE_CURRENT_SOURCE_DIR}/cli/cases)
add_test(NAME cli_commands COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/commands.sh $<TARGET_FILE:ics>
         ${CMAKE_SOURCE_DIR}/data)
add_test(NAME cli_determinism COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.sh $<TARGET_FILE:ics>
         ${CMAKE_SOURCE_DIR}/data)
add_test(NAME cli_exact_rounding COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/rounding.sh $<TARGET_FILE:ics>
         ${CMAKE_SOURCE_DIR}/data)
add_test(NAME cli_one_vocabulary COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/vocabulary.sh $<TARGET_FILE:ics>
         ${CMAKE_CURRENT_SOURCE_DIR}/cli/cases)
add_test(NAME cli_output_safety COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/output_safety.sh $<TARGET_FILE:ics>
         ${CMAKE_SOURCE_DIR}/data)
add_test(NAME cli_bench_quick COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bench.sh $<TARGET_FILE:ics>)
set_tests_properties(cli_bench_quick PROPERTIES TIMEOUT 300)
add_test(NAME cli_viewer_in_chromium COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/viewer.sh $<TARGET_FILE:ics>
         ${CMAKE_SOURCE_DIR}/data)
set_tests_properties(cli_viewer_in_chromium PROPERTIES TIMEOUT 600)
add_test(NAME cli_figures_render COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/figures.sh $<TARGET_FILE:ics>
         ${CMAKE_SOURCE_DIR}/data)
set_tests_properties(cli_figures_render PROPERTIES TIMEOUT 600)
add_test(NAME cli_schemas COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/schemas.sh $<TARGET_FILE:ics> ${CMAKE_SOURCE_DIR})
add_test(NAME cli_complete_criterion COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/complete.sh $<TARGET_FILE:ics>
         ${CMAKE_SOURCE_DIR}/data)
add_test(NAME cli_complete_in_scene_frame COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/complete_frame.sh $<TARGET_FILE:ics>
         ${CMAKE_CURRENT_SOURCE_DIR}/cli/cases)
add_test(NAME cli_batch_certify COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/batch.sh $<TARGET_FILE:ics>
         ${CMAKE_CURRENT_SOURCE_DIR}/cli/cases)
# The installed package, used by a separate project (off in the sanitizer build: the consumer
# is not built with the sanitizers its static libraries need).
option(ICS_TEST_PACKAGE "Test cmake --install with a consumer project" ON)
if(ICS_TEST_PACKAGE)
  add_test(NAME cmake_package_consumer COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/consumer.sh ${CMAKE_BINARY_DIR}
           ${CMAKE_SOURCE_DIR})
  set_tests_properties(cmake_package_consumer PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
endif()
if(ICS_PYTHON_BUILT)
  add_test(NAME python_module COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider -W ignore::DeprecationWarning
           ${CMAKE_SOURCE_DIR}/python/tests)
  set_tests_properties(python_module PROPERTIES TIMEOUT 600 ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;ICS_TOOL=$<TARGET_FILE:ics>;ICS_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endif()
