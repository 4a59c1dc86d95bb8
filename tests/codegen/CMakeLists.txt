# Code generation tests: the checked-in firmware/generated headers are up to date, and the
# generator's command line rejects bad mission files naming the key.

if(ROCKET_CODEGEN_PYTHON_EXECUTABLE)
  # Regenerates into the build tree and diffs against the checked-in files (exit 1 + diff).
  add_test(NAME codegen_up_to_date
    COMMAND "${ROCKET_CODEGEN_PYTHON_EXECUTABLE}" -B "${PROJECT_SOURCE_DIR}/codegen/generate.py"
            --mission "${ROCKET_MISSION_FILE}"
            --out "${CMAKE_CURRENT_BINARY_DIR}/regenerated"
            --compare-with "${PROJECT_SOURCE_DIR}/firmware/generated")
else()
  # Not silently passing: CTest reports this test as "Skipped".
  add_test(NAME codegen_up_to_date
    COMMAND "${CMAKE_COMMAND}" -E echo
            "SKIPPED: no python3 with tomllib and sympy found at configure time (apt-get install python3-sympy)")
  set_tests_properties(codegen_up_to_date PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
endif()
set_tests_properties(codegen_up_to_date PROPERTIES LABELS codegen)

rocket_add_test(codegen_cli_tests SOURCES test_generator_cli.cpp)
target_compile_definitions(codegen_cli_tests PRIVATE
  ROCKET_CODEGEN_PYTHON="${ROCKET_CODEGEN_PYTHON_EXECUTABLE}"
  ROCKET_GENERATE_PY="${PROJECT_SOURCE_DIR}/codegen/generate.py"
  ROCKET_REFERENCE_MISSION="${PROJECT_SOURCE_DIR}/codegen/missions/reference.toml"
  ROCKET_GENERATED_DIR="${PROJECT_SOURCE_DIR}/firmware/generated"
  ROCKET_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}/cli_tmp")
