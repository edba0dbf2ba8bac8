find_package(GTest REQUIRED)
include(GoogleTest)

set(MRTT_REFERENCE_DIR "${PROJECT_SOURCE_DIR}/../shared/reference"
    CACHE PATH "Golden instances and expected values (shared/reference)")

# One test program per module.
set(mrtt_tests robot sensor target_motion ekf metric quality_table greedy instance_json random_instance svg_chart
               output_file lsap set_packing optimal exhaustive bounds random_assignment solve compare comparison_store
               comparison_report replay_html simulation_figures
               scenario target_bank planner world simulator simulation_files edge_cases memory_limit vector_isa
               resilient network message sparse_quality_table sparse_lsap measurement_broadcast scan_broadcast robot_tracker robot_scan_tracker robot_agent robot_scan_agent planning_envelope
               gating cluster gnn jpda initiation gospa tracker scan_json tracks_csv radio_plan
               trials trials_store trials_report search_map search_policy track_planning)
if(EXISTS "${MRTT_REFERENCE_DIR}/expected.json")
  list(APPEND mrtt_tests reference)
else()
  message(WARNING "MRTT_REFERENCE_DIR=${MRTT_REFERENCE_DIR} has no expected.json: golden-value tests are not built")
endif()

# The helpers every test file shares (test_support.hpp), compiled once.
add_library(mrtt_test_support STATIC test_support.cpp)
target_link_libraries(mrtt_test_support PUBLIC mrtt::mrtt GTest::gtest nlohmann_json::nlohmann_json PRIVATE mrtt_warnings)

foreach(name IN LISTS mrtt_tests)
  add_executable(test_${name} test_${name}.cpp)
  target_link_libraries(test_${name} PRIVATE mrtt_test_support GTest::gtest_main mrtt_warnings)
  target_compile_definitions(test_${name} PRIVATE MRTT_REFERENCE_DIR="${MRTT_REFERENCE_DIR}")
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60)
endforeach()

# Tests of internals include the library's private headers (src/): the sparse optimum's conflict components.
target_include_directories(test_optimal PRIVATE ${PROJECT_SOURCE_DIR}/src)

# The SVG figures are also checked by a real XML parser (Debian: libxml2-utils, which scripts/setup installs).
find_program(MRTT_XMLLINT xmllint REQUIRED)
target_compile_definitions(test_svg_chart PRIVATE MRTT_XMLLINT="${MRTT_XMLLINT}")
target_compile_definitions(test_simulation_figures PRIVATE MRTT_XMLLINT="${MRTT_XMLLINT}")

# The replay page's self-check runs in headless Chromium (Debian package chromium).
find_program(MRTT_CHROMIUM NAMES chromium chromium-browser)
if(MRTT_CHROMIUM)
  target_compile_definitions(test_replay_html PRIVATE MRTT_CHROMIUM="${MRTT_CHROMIUM}")
else()
  message(WARNING "chromium not found: the replay page's headless browser test is not built")
endif()

if(MRTT_BUILD_APPS)
  add_executable(test_cli test_cli.cpp)
  target_link_libraries(test_cli PRIVATE mrtt_test_support GTest::gtest_main mrtt_warnings)
  target_compile_definitions(test_cli PRIVATE MRTT_CLI="$<TARGET_FILE:mrtt_cli>"
                                              MRTT_REFERENCE_DIR="${MRTT_REFERENCE_DIR}"
                                              MRTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_cli mrtt_cli)
  gtest_discover_tests(test_cli DISCOVERY_TIMEOUT 60)
endif()

# Every shipped scenario's simulation outputs, byte for byte (planning times masked), against the
# stored digests in golden/. After a deliberate change of behaviour, rerun with --update and say
# why in the commit.
if(MRTT_BUILD_APPS)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  add_test(NAME simulation_outputs_as_stored
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/golden/check_simulation_outputs.py
                   $<TARGET_FILE:mrtt_cli> ${PROJECT_SOURCE_DIR}/scenarios
                   ${CMAKE_CURRENT_SOURCE_DIR}/golden/simulation_outputs.sha256)
  # Likewise `mrtt solve --format json` of every algorithm on every golden instance.
  if(EXISTS "${MRTT_REFERENCE_DIR}/expected.json")
    add_test(NAME solve_outputs_as_stored
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/golden/check_solve_outputs.py
                     $<TARGET_FILE:mrtt_cli> ${MRTT_REFERENCE_DIR}
                     ${CMAKE_CURRENT_SOURCE_DIR}/golden/solve_outputs.sha256)
  endif()
endif()

# No built binary looks for libraries in the working directory (an empty run-path entry): the
# CLI, the libraries and the Python extension, as built and as installed.
if(MRTT_BUILD_APPS)
  set(python_module "$<TARGET_EXISTS:mrtt_python>")
  set(shared_libraries "$<BOOL:${BUILD_SHARED_LIBS}>")
  add_test(NAME run_paths_stay_out_of_the_working_directory
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_run_paths.py
                   $<TARGET_FILE:mrtt_cli> $<TARGET_FILE:mrtt_cli_installed>
                   "$<${shared_libraries}:$<TARGET_FILE:mrtt_core>;$<TARGET_FILE:mrtt_format>;$<TARGET_FILE:mrtt_report>>"
                   "$<${python_module}:$<TARGET_FILE:mrtt_python>;$<TARGET_FILE:mrtt_python_installed>>"
                   --run $<TARGET_FILE:mrtt_cli> --version
                   "$<${python_module}:--run;${CMAKE_COMMAND};-E;env;PYTHONPATH=$<TARGET_FILE_DIR:mrtt_python>/..;$<TARGET_PROPERTY:mrtt_python,MRTT_INTERPRETER>;-c;import mrtt>"
           COMMAND_EXPAND_LISTS)
endif()

# The library's layers (docs/architecture.md): no folder includes a folder above it.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME library_layers COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
# The umbrella header mrtt.hpp includes every public header.
add_test(NAME umbrella_header COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_umbrella_header.py ${PROJECT_SOURCE_DIR})
