# Flight target applications and their proof checks (cross builds: presets cortex-m7, cortex-m4f,
# aarch64-linux; see docs/targets.md). The target-side test programs are in tests/targets/.
set(ROCKET_TARGET_BOARD "" CACHE STRING "board support in firmware/targets/ (mps2 | linux)")
set(ROCKET_TARGET_NAME "${ROCKET_TARGET_BOARD}" CACHE STRING "flight target name")
option(ROCKET_TARGET_FLOAT "single-precision controller (Cortex-M4F)" OFF)
set(ROCKET_TEXT_BUDGET 262144 CACHE STRING "[bytes] flash budget (text + data) of each target ELF")
set(ROCKET_RAM_BUDGET 1048576 CACHE STRING "[bytes] RAM budget (data + bss) of each target ELF")
set(ROCKET_STACK_BUDGET 16384 CACHE STRING "[bytes] stack budget of the control step (measured)")

if(ROCKET_TARGET_BOARD STREQUAL "mps2")
  set(_board_def ROCKET_TARGET_BOARD_MPS2)
elseif(ROCKET_TARGET_BOARD STREQUAL "linux")
  set(_board_def ROCKET_TARGET_BOARD_LINUX)
else()
  message(FATAL_ERROR "ROCKET_TARGET_BOARD must be mps2 or linux (use a cross preset: docs/targets.md)")
endif()

add_library(rocket_target_board INTERFACE)
target_link_libraries(rocket_target_board INTERFACE rocket_firmware rocket_warnings)
target_compile_definitions(rocket_target_board INTERFACE ${_board_def} ROCKET_STACK_BUDGET=${ROCKET_STACK_BUDGET}U)
if(ROCKET_TARGET_FLOAT)
  target_compile_definitions(rocket_target_board INTERFACE ROCKET_TARGET_FLOAT)
endif()
# Per-function stack usage and call graph (.su / .ci beside the objects): toolchain/stack_report.py.
target_compile_options(rocket_target_board INTERFACE -fstack-usage -fcallgraph-info=su)

# The flight controller of this build, compiled once (common/target_controller.hpp) and linked into every
# image below; its objects are checked with each image's own.
add_library(rocket_target_controller OBJECT common/target_controller.cpp)
target_link_libraries(rocket_target_controller PRIVATE rocket_target_board)

# Proof tests of every target ELF: no heap / exception / RTTI machinery (on bare metal the linked ELF;
# on Linux the program's own objects, since static glibc carries malloc for itself), footprint budgets.
# A function (global): tests/targets/ calls it for the test images.
function(rocket_target_checks tgt)
  set(_tools ${PROJECT_SOURCE_DIR}/toolchain)
  if(ROCKET_TARGET_BOARD STREQUAL "mps2")
    set(_nm arm-none-eabi-nm)
    set(_objdump arm-none-eabi-objdump)
    add_test(NAME ${tgt}_no_heap COMMAND ${_tools}/check-no-heap.sh ${_objdump} ${_nm} $<TARGET_FILE:${tgt}>
             $<TARGET_OBJECTS:${tgt}> $<TARGET_OBJECTS:rocket_target_controller>)
    add_test(NAME ${tgt}_footprint COMMAND ${_tools}/check-footprint.sh arm-none-eabi-size $<TARGET_FILE:${tgt}>
             ${ROCKET_TEXT_BUDGET} ${ROCKET_RAM_BUDGET})
    set_tests_properties(${tgt}_footprint PROPERTIES LABELS target)
  else()
    set(_nm aarch64-linux-gnu-nm)
    set(_objdump aarch64-linux-gnu-objdump)
    add_test(NAME ${tgt}_no_heap COMMAND ${_tools}/check-no-heap.sh ${_objdump} ${_nm} -
             $<TARGET_OBJECTS:${tgt}> $<TARGET_OBJECTS:rocket_target_controller>)
  endif()
  set_tests_properties(${tgt}_no_heap PROPERTIES LABELS target)
endfunction()

if(ROCKET_TARGET_BOARD STREQUAL "mps2" AND NOT ROCKET_TARGET_FLOAT)
  add_executable(rocket_pil_mps2 mps2/pil_main.cpp $<TARGET_OBJECTS:rocket_target_controller>)
  target_link_libraries(rocket_pil_mps2 PRIVATE rocket_target_board)
  rocket_target_checks(rocket_pil_mps2)
  # Worst-case stack of the control step from the static call graph (-fstack-usage data).
  add_test(NAME rocket_pil_mps2_stack
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/toolchain/stack_report.py "FlightController<.*>::step\\(" ${ROCKET_STACK_BUDGET}
                   ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/rocket_pil_mps2.dir
                   ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/rocket_target_controller.dir)
  set_tests_properties(rocket_pil_mps2_stack PROPERTIES LABELS target)
endif()
if(ROCKET_TARGET_BOARD STREQUAL "linux")
  add_executable(rocket_flight_linux linux/flight_main.cpp $<TARGET_OBJECTS:rocket_target_controller>)
  target_link_libraries(rocket_flight_linux PRIVATE rocket_target_board)
  rocket_target_checks(rocket_flight_linux)
endif()
