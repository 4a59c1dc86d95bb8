# Desktop side: plant, scenarios, closed-loop simulator, the rocketsim command.
#   rocket_sim              scenario files, plants, closed-loop simulator, logs and reports (no CLI)
#   rocket_sim_controllers  host controllers and the controller registry (make_controller)
#   rocketsim               the command-line program (build/<preset>/host_sim/rocketsim)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

add_library(rocket_sim STATIC
  common/format.cpp
  scenario/scenario.cpp
  scenario/scenario_error.cpp
  scenario/scenario_json.cpp
  scenario/scenario_loader.cpp
  scenario/scenario_reference.cpp
  plant/disturbance.cpp
  plant/plant.cpp
  plant/plant_factory.cpp
  plant/rk4_plant.cpp
  sim/controller.cpp
  sim/csv_log.cpp
  sim/outcome.cpp
  sim/report.cpp
  sim/run_output.cpp
  sim/simulator.cpp
  sim/svg_plots.cpp)
target_include_directories(rocket_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rocket_sim
  PUBLIC rocket_firmware Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE rocket_warnings tomlplusplus::tomlplusplus)
target_compile_features(rocket_sim PUBLIC cxx_std_17)

add_library(rocket_sim_controllers STATIC
  controllers/mpc_controller.cpp
  controllers/mpc_controller_landing.cpp
  controllers/mpc_controller_landing_f32.cpp
  controllers/mpc_controller_paper.cpp
  controllers/pd_controller.cpp
  controllers/registry.cpp)
target_link_libraries(rocket_sim_controllers PUBLIC rocket_sim PRIVATE rocket_warnings)

add_executable(rocketsim
  cli/main.cpp
  cli/human_summary.cpp
  cli/simulate_command.cpp
  cli/stub_commands.cpp)
target_link_libraries(rocketsim PRIVATE rocket_sim_controllers CLI11::CLI11 rocket_warnings)
target_compile_definitions(rocketsim PRIVATE ROCKET_VERSION="${PROJECT_VERSION}")
