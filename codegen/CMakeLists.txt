# Code generation: firmware/generated/*.hpp from codegen/rocket_model.py + a mission file.
# The generated headers are checked in, so builds (and cross builds) need no Python. This
# directory only provides the `regenerate` target and the interpreter for the up-to-date test.

set(ROCKET_MISSION_FILE "${PROJECT_SOURCE_DIR}/codegen/missions/reference.toml"
    CACHE FILEPATH "Mission file the checked-in firmware/generated headers are generated from")

# A python3 that has tomllib (>= 3.11) and SymPy. Debian's /usr/bin/python3 first: a pyenv or
# virtualenv python3 earlier on PATH often lacks python3-sympy. Setting ROCKET_CODEGEN_PYTHON
# restricts the search to that interpreter. The result is ROCKET_CODEGEN_PYTHON_EXECUTABLE
# (empty when none works: `regenerate` then fails and the codegen tests report SKIPPED).
set(ROCKET_CODEGEN_PYTHON "" CACHE FILEPATH
    "python3 with SymPy for codegen/generate.py (empty: try /usr/bin/python3, then python3 on PATH)")
if(ROCKET_CODEGEN_PYTHON)
  set(_candidates "${ROCKET_CODEGEN_PYTHON}")
else()
  set(_candidates /usr/bin/python3)
  find_program(_rocket_path_python3 NAMES python3 NO_CACHE)
  if(_rocket_path_python3)
    list(APPEND _candidates "${_rocket_path_python3}")
  endif()
endif()
set(_found "")
foreach(_py IN LISTS _candidates)
  if(EXISTS "${_py}")
    execute_process(
      COMMAND "${_py}" -c "import tomllib, sympy"
      RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
    if(_rc EQUAL 0)
      set(_found "${_py}")
      break()
    endif()
  endif()
endforeach()
if(_found)
  message(STATUS "rocket codegen: using ${_found}")
else()
  message(WARNING "rocket codegen: no python3 with tomllib and sympy among '${_candidates}' "
                  "(apt-get install python3-sympy); `regenerate` is unavailable and the codegen "
                  "tests will report SKIPPED")
endif()
set(ROCKET_CODEGEN_PYTHON_EXECUTABLE "${_found}" CACHE INTERNAL "validated codegen python3")

set(ROCKET_CODEGEN_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/generate.py
    ${CMAKE_CURRENT_SOURCE_DIR}/rocket_model.py
    ${CMAKE_CURRENT_SOURCE_DIR}/mission_schema.py
    ${CMAKE_CURRENT_SOURCE_DIR}/cxx_emit.py)

if(ROCKET_CODEGEN_PYTHON_EXECUTABLE)
  add_custom_target(regenerate
    COMMAND "${ROCKET_CODEGEN_PYTHON_EXECUTABLE}" -B "${CMAKE_CURRENT_SOURCE_DIR}/generate.py"
            --mission "${ROCKET_MISSION_FILE}"
            --out "${PROJECT_SOURCE_DIR}/firmware/generated"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    COMMENT "Regenerating firmware/generated from ${ROCKET_MISSION_FILE}"
    SOURCES ${ROCKET_CODEGEN_SOURCES}
    VERBATIM)
else()
  add_custom_target(regenerate
    COMMAND ${CMAKE_COMMAND} -E echo
            "regenerate: no python3 with tomllib and sympy was found at configure time"
    COMMAND ${CMAKE_COMMAND} -E false
    VERBATIM)
endif()
