# Target-side test programs (cross builds only: they run under CMAKE_CROSSCOMPILING_EMULATOR, QEMU), with the
# proof checks of every target ELF (rocket_target_checks, firmware/targets/CMakeLists.txt). The images are
# written beside the flight images (firmware/targets/ of the build tree): `rocketsim pil` finds target_faults
# there (docs/cli.md).
set(_images_dir ${PROJECT_BINARY_DIR}/firmware/targets)

function(rocket_target_test name source)
  add_executable(${name} ${source} $<TARGET_OBJECTS:rocket_target_controller>)
  target_link_libraries(${name} PRIVATE rocket_target_board)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${_images_dir})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 900 LABELS target)
  rocket_target_checks(${name})
endfunction()

rocket_target_test(target_units test_units.cpp)
rocket_target_test(target_landing test_landing.cpp)

# The tick contract under faults (docs/tick-contract.md): a test image with the fault hook compiled in and
# its own controller instance (the flight images' controller objects have none). On the Cortex-M7 every
# tick of every scenario is checked against ROCKET_TICK_COST_LIMIT instructions.
if(ROCKET_TARGET_BOARD STREQUAL "mps2" AND NOT ROCKET_TARGET_FLOAT)
  set(_tick_limit 4000000)
else()
  set(_tick_limit 0)
endif()
set(ROCKET_TICK_COST_LIMIT ${_tick_limit} CACHE STRING "[instructions] per-tick limit of target_faults (0: report only)")
add_executable(target_faults test_faults.cpp)
target_link_libraries(target_faults PRIVATE rocket_target_board)
target_compile_definitions(target_faults PRIVATE ROCKET_FAULT_INJECTION=1 ROCKET_TICK_COST_LIMIT=${ROCKET_TICK_COST_LIMIT})
set_target_properties(target_faults PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${_images_dir})
add_test(NAME target_faults COMMAND target_faults)
set_tests_properties(target_faults PROPERTIES TIMEOUT 900 LABELS target)
