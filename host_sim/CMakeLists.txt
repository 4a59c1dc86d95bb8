# Desktop side: plant, scenarios, closed-loop simulator, the rocketsim command.
#   rocket_sim              scenario files, plants, closed-loop simulator, logs and reports (no CLI)
#   rocket_sim_controllers  host controllers and the controller registry (make_controller)
#   rocketsim               the command-line program (build/<preset>/host_sim/rocketsim)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(Chipmunk REQUIRED)  # the rigid-body plant (libchipmunk-dev, scripts/install-deps.sh)

add_library(rocket_sim STATIC
  common/format.cpp
  scenario/scenario.cpp
  scenario/scenario_error.cpp
  scenario/scenario_json.cpp
  scenario/scenario_loader.cpp
  scenario/scenario_reference.cpp
  scenario/landing_envelope.cpp
  scenario/scenario_toml.cpp
  plant/aerodynamics.cpp
  plant/chipmunk_plant.cpp
  plant/disturbance.cpp
  plant/plant.cpp
  plant/plant_factory.cpp
  plant/rk4_plant.cpp
  sim/actuator_model.cpp
  sim/command_smoothness.cpp
  sim/controller.cpp
  sim/csv_log.cpp
  sim/fault_schedule.cpp
  sim/outcome.cpp
  sim/report.cpp
  sim/run_output.cpp
  sim/run_plots.cpp
  sim/simulator.cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/sim/run_plots.cmake)  # ROCKET_PLOT_PYTHON / ROCKET_PLOT_SCRIPT for sim/run_plots.cpp
target_include_directories(rocket_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rocket_sim
  PUBLIC rocket_firmware Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE rocket_warnings tomlplusplus::tomlplusplus Chipmunk::Chipmunk)
target_compile_features(rocket_sim PUBLIC cxx_std_17)

# The double landing controller compiled once (host_sim/instances/landing_f64.hpp), linked by every library
# and test that flies it.
add_library(rocket_landing_f64 STATIC instances/landing_f64.cpp)
target_link_libraries(rocket_landing_f64 PUBLIC rocket_firmware PRIVATE rocket_warnings)
# The same unit without the sanitizers, at -O2, for the long closed-loop tests of a sanitizer build whose
# subject is landing quality (tests/mpc: the envelope landings; docs/ci-time.md). A test adds these objects
# to its own: they come before every archive on the link line, so the linker takes the controller from them
# and never pulls the sanitized member (if it did, the duplicate definitions would fail the link).
if(ROCKET_SANITIZE)
  add_library(rocket_landing_f64_unsanitized OBJECT instances/landing_f64.cpp)
  target_link_libraries(rocket_landing_f64_unsanitized PRIVATE rocket_firmware rocket_warnings)
  target_compile_options(rocket_landing_f64_unsanitized PRIVATE -fno-sanitize=all -O2)
endif()

add_library(rocket_sim_controllers STATIC
  controllers/mpc_controller.cpp
  controllers/mpc_controller_landing.cpp
  controllers/mpc_controller_landing_f32.cpp
  controllers/mpc_controller_paper.cpp
  controllers/pd_controller.cpp
  controllers/registry.cpp)
target_link_libraries(rocket_sim_controllers PUBLIC rocket_sim rocket_landing_f64 PRIVATE rocket_warnings)

# Ipopt reference (host verification only, never in firmware/), built only when pkg-config finds Ipopt:
#   rocket_ipopt   the landing TNLP, its solver wrapper and the "ipopt" controller (host_sim/ipopt/)
#   rocket_verify  the `rocketsim verify` harness (host_sim/verify/)
if(TARGET PkgConfig::IPOPT)
  add_library(rocket_ipopt STATIC ipopt/ipopt_options.cpp ipopt/nlp_error.cpp ipopt/landing_tnlp.cpp
              ipopt/ipopt_solver.cpp controllers/ipopt_controller.cpp)
  # the fuel-optimal reference of `rocketsim optimal` (free final time)
  target_sources(rocket_ipopt PRIVATE ipopt/fuel_optimal_problem.cpp ipopt/fuel_optimal_guess.cpp
                 ipopt/fuel_optimal_tnlp.cpp ipopt/fuel_optimal_solver.cpp ipopt/fuel_optimal_report.cpp)
  target_link_libraries(rocket_ipopt PUBLIC rocket_sim rocket_landing_f64 PRIVATE PkgConfig::IPOPT rocket_warnings)
  add_library(rocket_verify STATIC verify/verify.cpp verify/active_set.cpp)
  target_link_libraries(rocket_verify PUBLIC rocket_ipopt rocket_sim_controllers PRIVATE rocket_warnings)
  target_link_libraries(rocket_sim_controllers PRIVATE rocket_ipopt)
  target_compile_definitions(rocket_sim_controllers PRIVATE ROCKET_HAVE_IPOPT=1)
endif()

# Monte Carlo campaigns (host_sim/montecarlo/, `rocketsim montecarlo`):
#   rocket_campaign    campaign files and the portable sampler (no controller: the campaign fuzzer links it)
#   rocket_montecarlo  per-run rows, the summary, the fingerprint and the thread pool that flies the runs
find_package(Threads REQUIRED)
add_library(rocket_campaign STATIC montecarlo/campaign.cpp montecarlo/sampler.cpp)
target_link_libraries(rocket_campaign PUBLIC rocket_sim PRIVATE rocket_warnings tomlplusplus::tomlplusplus)
add_library(rocket_montecarlo STATIC
  montecarlo/campaign_runner.cpp
  montecarlo/campaign_summary.cpp
  montecarlo/fingerprint.cpp
  montecarlo/run_row.cpp)
target_link_libraries(rocket_montecarlo
  PUBLIC rocket_campaign rocket_sim_controllers Threads::Threads
  PRIVATE rocket_warnings)

add_executable(rocketsim
  cli/main.cpp
  cli/human_summary.cpp
  cli/montecarlo_command.cpp
  cli/simulate_command.cpp)
target_link_libraries(rocketsim PRIVATE rocket_montecarlo rocket_sim_controllers CLI11::CLI11 rocket_warnings)
target_compile_definitions(rocketsim PRIVATE ROCKET_VERSION="${PROJECT_VERSION}")
target_sources(rocketsim PRIVATE cli/verify_command.cpp cli/optimal_command.cpp)
# rocketsim pil: the controller on the emulated flight target (host_sim/pil/, docs/targets.md)
target_sources(rocketsim PRIVATE cli/pil_command.cpp pil/tcp_link.cpp pil/qemu_process.cpp pil/pil_controller.cpp
               pil/native_twin.cpp)
target_compile_definitions(rocketsim PRIVATE ROCKET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_source_files_properties(pil/native_twin.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
target_sources(rocketsim PRIVATE pil/child_process_link.cpp pil/target_fault_scenarios.cpp)
# The PIL run's native twin (docs/targets.md, "Agreement"): the Linux flight loop of firmware/targets/linux
# built for this host with the Cortex-M7 image's arithmetic: scalar (no auto-vectorization, Eigen's own
# vectorization off, so the same order of sums), no FMA contraction, the x86-64 baseline instruction set,
# and the firmware's own sin and cos (ROCKET_PORTABLE_TRIG, as in the flight images): a difference between
# the two is a bug, never round-off. rocketsim pil runs it beside itself over pipes.
add_executable(rocket_pil_twin ${PROJECT_SOURCE_DIR}/firmware/targets/linux/flight_main.cpp
                               ${PROJECT_SOURCE_DIR}/firmware/targets/common/target_controller.cpp)
target_include_directories(rocket_pil_twin PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(rocket_pil_twin PRIVATE Eigen3::Eigen rocket_warnings)
target_compile_features(rocket_pil_twin PRIVATE cxx_std_17)
target_compile_definitions(rocket_pil_twin PRIVATE ROCKET_TARGET_BOARD_LINUX EIGEN_DONT_VECTORIZE ROCKET_PORTABLE_TRIG=1
                                                   ROCKET_STACK_BUDGET=16384U)
target_compile_options(rocket_pil_twin PRIVATE -march=x86-64 -mtune=generic -fno-tree-vectorize -fno-tree-slp-vectorize
                                               -ffp-contract=off -fno-math-errno -fno-exceptions -fno-rtti)
add_dependencies(rocketsim rocket_pil_twin)
# rocketsim bench: the fixed-tick runner (host_sim/bench/, docs/performance.md)
add_library(rocket_bench STATIC bench/bench_stats.cpp bench/bench_runner.cpp bench/bench_controller.cpp)
target_link_libraries(rocket_bench PUBLIC rocket_sim rocket_landing_f64 PRIVATE rocket_warnings)
target_sources(rocketsim PRIVATE cli/bench_command.cpp)
target_link_libraries(rocketsim PRIVATE rocket_bench)
if(TARGET PkgConfig::IPOPT)
  target_link_libraries(rocketsim PRIVATE rocket_verify)
  target_compile_definitions(rocketsim PRIVATE ROCKET_HAVE_IPOPT=1)
endif()
