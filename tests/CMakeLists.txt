include(GoogleTest)

# CTest runs tests side by side (ctest -j); each test's OpenMP loops use one thread so that they
# never oversubscribe the cores (tests of thread counts set their own).
set(DMLS_TEST_ENVIRONMENT ENVIRONMENT OMP_NUM_THREADS=1)

# The tests' own code is compiled at -O1 whatever the build type: what they time and stress is in
# the libraries (built as configured), and -O3 would make their compile half as long again.
# (Sanitized builds choose their levels in dmls_warnings, CMakeLists.txt.) At -O1 GCC 12 reports
# maybe-uninitialized falsely inside Eigen's copies, so that warning is off for the tests.
add_library(dmls_test_options INTERFACE)
if(NOT DMLS_SANITIZE)
  target_compile_options(dmls_test_options INTERFACE -O1 -Wno-maybe-uninitialized)
endif()
target_link_libraries(dmls_test_options INTERFACE dmls_warnings GTest::gtest_main)

# Unit and property tests of the engine alone: their own binary, so that CI can build and run
# them under the sanitizers without the rest (CTest label `engine`).
add_executable(dmls_engine_tests
  engine/test_contact_time_scales.cpp
  engine/test_contact_models.cpp
  engine/test_dem_system.cpp
  engine/test_thread_governor.cpp
  engine/test_neighbor_list.cpp
  engine/test_pair_slots.cpp
  engine/test_block_queue.cpp
  engine/test_wall_contacts.cpp
  engine/test_coupled_conduction.cpp
  engine/test_material_check.cpp
)
add_subdirectory(walls)
add_subdirectory(insertion)
add_subdirectory(laser)
add_subdirectory(thermal)
add_subdirectory(process)
target_link_libraries(dmls_engine_tests PRIVATE dmls_engine dmls_test_options)
# The engine tests start from the benchmark problem's powder and bed (tests/support/engine_inputs.hpp).
target_include_directories(dmls_engine_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                     ${PROJECT_SOURCE_DIR}/bench)
target_compile_definitions(dmls_engine_tests PRIVATE DMLS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(dmls_engine_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS engine
                     ${DMLS_TEST_ENVIRONMENT})

# The input loader and the campaign store without simulations: their own binary, so that CI can
# run them too under the sanitizers (CTest label `input-and-store`; the executable they call on
# bad input is built with them).
add_executable(dmls_input_store_tests
  config/test_units.cpp
  config/test_schema.cpp
  config/test_loader.cpp
  config/test_input_reference.cpp
  config/test_input_file.cpp
  config/test_temperature_tables.cpp
  config/test_heat_path_keys.cpp
  config/test_plausibility.cpp
  config/test_wall_keys.cpp
  config/test_contact_keys.cpp
  config/test_powder_seed.cpp
  config/test_input_material.cpp
  config/test_process_words.cpp
  config/test_source_keys.cpp
  campaign/test_campaign_store.cpp
  campaign/test_campaign_settings.cpp
)
target_link_libraries(dmls_input_store_tests PRIVATE dmls_study dmls_test_options)
target_include_directories(dmls_input_store_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(dmls_input_store_tests PRIVATE
  DMLS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DMLS_EXECUTABLE="$<TARGET_FILE:dmls-study>")
add_dependencies(dmls_input_store_tests dmls-study)
# Like the study layer it tests: at -O0 in CI's sanitized build (CMakeLists.txt).
if(DMLS_SANITIZE AND NOT DMLS_SANITIZE_ALL)
  set_target_properties(dmls_input_store_tests PROPERTIES DMLS_SANITIZED_AT_O0 ON)
endif()
gtest_discover_tests(dmls_input_store_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS input-and-store
                     ${DMLS_TEST_ENVIRONMENT})

# Unit and property tests of the other libraries, and of the command line.
add_executable(dmls_tests
  csv/test_csv_reader.cpp
  csv/test_csv_table.cpp
  reports/test_encodings.cpp
  reports/test_html_page.cpp
  reports/test_plot_folder.cpp
  reports/test_vtk_polydata.cpp
  reports/test_answer.cpp
  reports/test_display_tables.cpp
  reports/test_zero_contour.cpp
  reports/test_compare_report.cpp
  reports/test_campaign_plots.cpp
  cli/test_command_line.cpp
  simulation/test_mechanics_progress.cpp
  simulation/test_bed_structure.cpp
  simulation/test_surface_estimate.cpp
)
add_subdirectory(optimizer)
add_subdirectory(design)
add_subdirectory(campaign)
add_subdirectory(calibration)
target_link_libraries(dmls_tests PRIVATE dmls_study dmls_test_options hdf5::hdf5)
target_include_directories(dmls_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The plot tests run gnuplot; the report tests also check the .vtp files with xmllint when found.
find_program(DMLS_GNUPLOT_PROGRAM gnuplot)
find_program(DMLS_XMLLINT_PROGRAM xmllint)
if(NOT DMLS_GNUPLOT_PROGRAM)
  set(DMLS_GNUPLOT_PROGRAM gnuplot)
endif()
if(NOT DMLS_XMLLINT_PROGRAM)
  set(DMLS_XMLLINT_PROGRAM "")
endif()
target_compile_definitions(dmls_tests PRIVATE
  DMLS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DMLS_EXECUTABLE="$<TARGET_FILE:dmls-study>"
  DMLS_TEST_GNUPLOT="${DMLS_GNUPLOT_PROGRAM}")
if(DMLS_MPI)
  target_compile_definitions(dmls_tests PRIVATE DMLS_WITH_MPI=1 DMLS_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
add_dependencies(dmls_tests dmls-study)
gtest_discover_tests(dmls_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit
                     ${DMLS_TEST_ENVIRONMENT})

# Validation cases at reduced size: physics against theory (CTest label `validation`); and the
# references they are checked against (the ZBS correlation, the gas-gap quadrature).
add_executable(dmls_validation_tests validation/test_validation_cases.cpp
  validation/test_zbs_correlation.cpp validation/test_gas_gap_reference.cpp)
target_link_libraries(dmls_validation_tests PRIVATE dmls_study dmls_test_options)
# COST: without the timings of an earlier run (a fresh clone: CI) CTest starts the costliest
# first, so that the longest cases (the reduced hopper takes 80 s) do not run alone at the end.
gtest_discover_tests(dmls_validation_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS validation
                     COST 60 ${DMLS_TEST_ENVIRONMENT})

# The reports end to end: a tiny campaign, its report, plots and ParaView files (CTest label
# `integration`).
add_executable(dmls_report_tests reports/test_report_integration.cpp)
target_link_libraries(dmls_report_tests PRIVATE dmls_reports dmls_test_options)
target_include_directories(dmls_report_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(dmls_report_tests PRIVATE
  DMLS_EXECUTABLE="$<TARGET_FILE:dmls-study>"
  DMLS_TEST_XMLLINT="${DMLS_XMLLINT_PROGRAM}"
  DMLS_TEST_VERSION="${PROJECT_VERSION}")
add_dependencies(dmls_report_tests dmls-study)
# One CTest test for the whole binary: its tests share one campaign run (SetUpTestSuite), which
# CTest would otherwise repeat in a process per test.
add_test(NAME ReportOfACampaign COMMAND dmls_report_tests)
set_tests_properties(ReportOfACampaign PROPERTIES LABELS integration COST 30
                                                  ${DMLS_TEST_ENVIRONMENT})

# The layering of docs/architecture.md: scripts/check-layering.sh passes on this tree and refuses
# copies of it with a forbidden include planted (CTest label `layering`; CI also runs the check
# itself first).
add_test(NAME LayeringCheck
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering/test_check_layering.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(LayeringCheck PROPERTIES LABELS layering)
