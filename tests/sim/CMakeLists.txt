# Host simulator: scenario files, RK4 plant, closed-loop simulator, CSV log, rocketsim command line.
set(_sim_defs ROCKET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

rocket_add_test(test_sim_scenario SOURCES test_scenario.cpp LIBS rocket_sim)
target_compile_definitions(test_sim_scenario PRIVATE ${_sim_defs})

rocket_add_test(test_sim_plant SOURCES test_rk4_plant.cpp LIBS rocket_sim)

rocket_add_test(test_sim_loop SOURCES test_simulator.cpp test_csv_log.cpp LIBS rocket_sim)

rocket_add_test(test_sim_cli SOURCES test_cli.cpp LIBS rocket_sim)
target_compile_definitions(test_sim_cli PRIVATE ${_sim_defs} ROCKETSIM_PATH="$<TARGET_FILE:rocketsim>")
add_dependencies(test_sim_cli rocketsim)
