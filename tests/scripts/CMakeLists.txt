# The README's commands: scripts/land.sh --json keeps stdout to the one JSON object.
# Runs only in a preset build (build/<preset>), since land.sh configures and builds by preset name.
get_filename_component(_preset "${CMAKE_BINARY_DIR}" NAME)
if(CMAKE_BINARY_DIR STREQUAL "${PROJECT_SOURCE_DIR}/build/${_preset}")
  add_test(NAME land_script_json COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/land_json.sh ${_preset})
  set_tests_properties(land_script_json PROPERTIES TIMEOUT 600)
else()
  add_test(NAME land_script_json COMMAND "${CMAKE_COMMAND}" -E echo
           "SKIPPED: not a preset build directory (build/<preset>)")
  set_tests_properties(land_script_json PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
endif()
