# Host simulator: scenario files, RK4 plant, closed-loop simulator, CSV log, rocketsim command line.
set(_sim_defs ROCKET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

rocket_add_test(test_sim_scenario SOURCES test_scenario.cpp test_ocp_from_scenario.cpp LIBS rocket_sim)
target_compile_definitions(test_sim_scenario PRIVATE ${_sim_defs})

rocket_add_test(test_sim_plant SOURCES test_rk4_plant.cpp LIBS rocket_sim)

rocket_add_test(test_sim_faults SOURCES test_fault_schedule.cpp LIBS rocket_sim)

rocket_add_test(test_sim_chipmunk SOURCES test_chipmunk_plant.cpp LIBS rocket_sim)

rocket_add_test(test_sim_aero SOURCES test_aerodynamics.cpp LIBS rocket_sim)

rocket_add_test(test_sim_loop SOURCES test_simulator.cpp test_csv_log.cpp test_command_smoothness.cpp LIBS rocket_sim)

rocket_add_test(test_sim_bench SOURCES test_bench.cpp LIBS rocket_bench)  # rocketsim bench (host_sim/bench/)
target_compile_definitions(test_sim_bench PRIVATE ROCKETSIM_PATH="$<TARGET_FILE:rocketsim>")
add_dependencies(test_sim_bench rocketsim)

rocket_add_test(test_sim_cli SOURCES test_cli.cpp LIBS rocket_sim)
target_compile_definitions(test_sim_cli PRIVATE ${_sim_defs} ROCKETSIM_PATH="$<TARGET_FILE:rocketsim>")
add_dependencies(test_sim_cli rocketsim)

# Figures of a run directory (host_sim/sim/run_plots.*, scripts/plots/plot_run.py).
rocket_add_test(test_sim_plots SOURCES test_run_plots.cpp LIBS rocket_sim)
target_compile_definitions(test_sim_plots PRIVATE
  ROCKET_PLOT_HAS_MATPLOTLIB=$<BOOL:${ROCKET_PLOT_PYTHON_HAS_MATPLOTLIB}>)
add_test(NAME sim_plot_script
  COMMAND "${CMAKE_COMMAND}" -DROCKETSIM=$<TARGET_FILE:rocketsim> -DPYTHON=${ROCKET_PLOT_PYTHON_EXECUTABLE}
          -DSCRIPT=${PROJECT_SOURCE_DIR}/scripts/plots/plot_run.py -DWORK=${CMAKE_CURRENT_BINARY_DIR}/plot_script_test
          -P ${CMAKE_CURRENT_SOURCE_DIR}/plot_script_test.cmake)
set_tests_properties(sim_plot_script PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:" TIMEOUT 600)
