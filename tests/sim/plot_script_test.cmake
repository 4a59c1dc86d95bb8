# CTest script test of scripts/plots/plot_run.py on real `rocketsim simulate --out` logs.
#   cmake -DROCKETSIM=... -DPYTHON=... -DSCRIPT=... -DWORK=... -P plot_script_test.cmake
# 1. Two 1 s runs (rti: with predictions; pd: without) -> rocketsim itself wrote the PNGs next to the CSV.
# 2. plot_run.py RUN --compare OTHER --out PNG_DIR --prefix p- -> the four PNGs, non-empty, PNG signature.
# 3. A malformed log.csv and a missing run directory -> exit 2 and one line on stderr.
# Without matplotlib the test prints "SKIPPED: ..." (CTest: Skipped) unless the environment sets CI, where it fails.

foreach(v ROCKETSIM PYTHON SCRIPT WORK)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "plot_script_test: -D${v}= is required")
  endif()
endforeach()

set(_have_mpl FALSE)
if(PYTHON AND EXISTS "${PYTHON}")
  execute_process(COMMAND "${PYTHON}" -c "import matplotlib, numpy" RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
  if(_rc EQUAL 0)
    set(_have_mpl TRUE)
  endif()
endif()
if(NOT _have_mpl)
  if(DEFINED ENV{CI})
    message(FATAL_ERROR "plot_script_test: CI is set but '${PYTHON}' has no matplotlib (install python3-matplotlib)")
  endif()
  message("SKIPPED: no python3 with matplotlib ('${PYTHON}'); apt-get install python3-matplotlib")
  return()
endif()

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

function(expect_png path)
  if(NOT EXISTS "${path}")
    message(FATAL_ERROR "plot_script_test: ${path} was not written")
  endif()
  file(SIZE "${path}" _size)
  file(READ "${path}" _sig LIMIT 8 HEX)
  if(NOT _sig STREQUAL "89504e470d0a1a0a" OR _size LESS 1000)
    message(FATAL_ERROR "plot_script_test: ${path} is not a PNG with content (${_size} bytes, starts ${_sig})")
  endif()
endfunction()

# 1. Short runs; rocketsim runs the plot script itself. stdout must stay one JSON object.
foreach(ctrl rti pd)
  execute_process(
    COMMAND "${ROCKETSIM}" simulate --controller ${ctrl} --t-max 1 --quiet --json --out "${WORK}/${ctrl}"
    RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "plot_script_test: rocketsim simulate --controller ${ctrl} exited ${_rc}: ${_err}")
  endif()
  if(_err MATCHES "warning")
    message(FATAL_ERROR "plot_script_test: rocketsim warned: ${_err}")
  endif()
  string(JSON _outcome ERROR_VARIABLE _json_err GET "${_out}" outcome)
  if(_json_err)
    message(FATAL_ERROR "plot_script_test: stdout of --json is not one JSON object: ${_json_err}: ${_out}")
  endif()
  foreach(png panels trajectory solve_time)
    expect_png("${WORK}/${ctrl}/${png}.png")
  endforeach()
endforeach()

# 2. The script on its own, with a comparison.
execute_process(
  COMMAND "${PYTHON}" -B "${SCRIPT}" "${WORK}/rti" --compare "${WORK}/pd" --out "${WORK}/png" --prefix p-
  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "plot_script_test: plot_run.py exited ${_rc}: ${_err}")
endif()
foreach(png panels trajectory solve_time solve_time_compare)
  expect_png("${WORK}/png/p-${png}.png")
  if(NOT _out MATCHES "p-${png}.png")
    message(FATAL_ERROR "plot_script_test: p-${png}.png not listed on stdout: ${_out}")
  endif()
endforeach()

# 3. Bad input: exit 2, one line naming the file.
file(MAKE_DIRECTORY "${WORK}/bad")
file(WRITE "${WORK}/bad/log.csv" "t,x,y,alpha\n0,1,2\n")
foreach(case "${WORK}/bad;log.csv" "${WORK}/missing;missing")
  list(GET case 0 _dir)
  list(GET case 1 _needle)
  execute_process(COMMAND "${PYTHON}" -B "${SCRIPT}" "${_dir}" --out "${WORK}/bad_png"
                  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  string(STRIP "${_err}" _err)
  if(NOT _rc EQUAL 2 OR _err MATCHES "\n" OR NOT _err MATCHES "^plot_run.py: error: .*${_needle}")
    message(FATAL_ERROR "plot_script_test: ${_dir}: expected exit 2 and one error line naming ${_needle}, "
                        "got exit ${_rc}: '${_err}'")
  endif()
endforeach()
message("plot_script_test: ok")
