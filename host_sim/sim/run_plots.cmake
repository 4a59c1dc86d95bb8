# The interpreter and script behind `rocketsim simulate --out DIR` figures (host_sim/sim/run_plots.cpp).
# Included from host_sim/CMakeLists.txt. Sets ROCKET_PLOT_PYTHON_EXECUTABLE (cache, internal):
#   ROCKET_PLOT_PYTHON when set; else Debian's /usr/bin/python3 when it has matplotlib (a pyenv or virtualenv
#   python3 earlier on PATH often lacks it); else the interpreter find_package(Python3) finds, even without
#   matplotlib (rocketsim then warns at run time and still writes the CSV and JSON); else empty.
set(ROCKET_PLOT_SCRIPT "${PROJECT_SOURCE_DIR}/scripts/plots/plot_run.py")
set(ROCKET_PLOT_PYTHON "" CACHE FILEPATH
    "python3 with matplotlib for scripts/plots/plot_run.py (empty: /usr/bin/python3 if it has matplotlib, else find_package(Python3))")

function(_rocket_has_matplotlib python out_var)
  execute_process(COMMAND "${python}" -c "import matplotlib, numpy"
                  RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
  if(_rc EQUAL 0)
    set(${out_var} TRUE PARENT_SCOPE)
  else()
    set(${out_var} FALSE PARENT_SCOPE)
  endif()
endfunction()

set(_plot_python "")
set(_plot_ok FALSE)
if(ROCKET_PLOT_PYTHON)
  set(_plot_python "${ROCKET_PLOT_PYTHON}")
else()
  if(EXISTS /usr/bin/python3)
    _rocket_has_matplotlib(/usr/bin/python3 _system_ok)
    if(_system_ok)
      set(Python3_EXECUTABLE /usr/bin/python3)  # the documented hint of FindPython3
    endif()
  endif()
  find_package(Python3 COMPONENTS Interpreter QUIET)
  if(Python3_Interpreter_FOUND)
    set(_plot_python "${Python3_EXECUTABLE}")
  endif()
endif()

if(_plot_python)
  _rocket_has_matplotlib("${_plot_python}" _plot_ok)
  if(_plot_ok)
    message(STATUS "rocket plots: using ${_plot_python} (matplotlib found)")
  else()
    message(WARNING "rocket plots: ${_plot_python} has no matplotlib (apt-get install python3-matplotlib): "
                    "`rocketsim simulate --out` writes the CSV and JSON only and warns")
  endif()
else()
  message(WARNING "rocket plots: no python3 found: `rocketsim simulate --out` writes the CSV and JSON only")
endif()
set(ROCKET_PLOT_PYTHON_EXECUTABLE "${_plot_python}" CACHE INTERNAL "python3 for scripts/plots/plot_run.py")
set(ROCKET_PLOT_PYTHON_HAS_MATPLOTLIB "${_plot_ok}" CACHE INTERNAL "ROCKET_PLOT_PYTHON_EXECUTABLE imports matplotlib")

set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/run_plots.cpp PROPERTIES COMPILE_DEFINITIONS
  "ROCKET_PLOT_PYTHON=\"${ROCKET_PLOT_PYTHON_EXECUTABLE}\";ROCKET_PLOT_SCRIPT=\"${ROCKET_PLOT_SCRIPT}\"")
