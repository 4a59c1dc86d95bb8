// Instruction counts of the control step for scripts/callgrind-tick.sh: the reference landing (restarted
// at touchdown) in closed loop with the RK4 plant, the firmware controller without a clock (so the counted
// code is the same on every run). Under `valgrind --tool=callgrind --collect-atstart=no` only step() is
// collected, and the counters are dumped after every tick (one callgrind.out.<pid>.<n> per tick, n = 1..);
// outside valgrind the client requests do nothing.
//
// Usage: rocket_callgrind_tick [TICKS]   (default 500 = 10 s at 50 Hz; the script passes 1300)
#include <valgrind/callgrind.h>

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "host_sim/bench/bench_controller.hpp"
#include "host_sim/plant/plant_factory.hpp"

int main(int argc, char** argv) {
  using namespace rocket::sim;
  long ticks = 500;
  if (argc > 1) {
    char* end = nullptr;
    ticks = std::strtol(argv[1], &end, 10);
    if (end == argv[1] || *end != '\0' || ticks < 1 || ticks > 100000) {
      std::fprintf(stderr, "rocket_callgrind_tick: TICKS must be an integer in 1..100000 (got '%s')\n", argv[1]);
      return 2;
    }
  }
  const Scenario scenario = reference_scenario();
  const double period = 1.0 / scenario.simulation.rate_hz;
  const double t_max = scenario.simulation.t_max > 0.0 ? scenario.simulation.t_max : scenario.touchdown.t_max;
  auto controller = std::make_unique<bench::BenchController>(false);
  std::unique_ptr<Plant> plant = make_plant("rk4", scenario);
  plant->reset(0.0, scenario.initial.state);
  controller->reset(scenario, period);
  double t = 0.0;
  int flights = 1;
  long optimal = 0;
  for (long k = 0; k < ticks; ++k) {
    const Vec6 x = plant->state();
    CALLGRIND_TOGGLE_COLLECT;
    const bench::BenchTick tick = controller->step(t, x);
    CALLGRIND_TOGGLE_COLLECT;
    CALLGRIND_DUMP_STATS;
    optimal += tick.qp_iterations >= 0 ? 1 : 0;
    plant->advance(Vec2(tick.thrust, tick.nozzle), period);
    t += period;
    if (plant->touchdown().has_value() || t >= t_max) {
      plant->reset(0.0, scenario.initial.state);
      controller->reset(scenario, period);
      t = 0.0;
      ++flights;
    }
  }
  std::printf("ticks %ld flights %d\n", ticks, flights);
  return optimal == ticks ? 0 : 1;
}
