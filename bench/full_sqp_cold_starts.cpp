// Measurement, not a test: the full-mode SQP from cold starts across the landing envelope, for
// docs/design.md ("The SQP"). The starts of the envelope test and the reference start, then RANDOM
// further points of the envelope box (tests/support/envelope_starts.hpp, Lcg(SEED)). Per start: status,
// SQP iterations, KKT residual, Hessian corrections, objective, wall time; then the summary.
//
// Usage: full_sqp_cold_starts [RANDOM [SEED [ITERATIONS]]]   (defaults 40, 7, 200)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "firmware/mpc/ocp_config.hpp"
#include "firmware/mpc/ocp_dims.hpp"
#include "firmware/mpc/sqp_solver.hpp"
#include "tests/support/envelope_starts.hpp"

namespace {

using T = double;
using Solver = rocket::mpc::SqpSolver<T, rocket::mpc::LandingOcpDims>;

bool parse_int(const char* text, long lo, long hi, long& out) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < lo || v > hi) return false;
  out = v;
  return true;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace rocket;
  long random = 40, seed = 7, iterations = 200;
  const char* names[3] = {"RANDOM", "SEED", "ITERATIONS"};
  long* values[3] = {&random, &seed, &iterations};
  const long hi[3] = {10000, 1L << 40, 100000};
  for (int i = 1; i < argc && i <= 3; ++i) {
    if (!parse_int(argv[i], 0, hi[i - 1], *values[i - 1])) {
      std::fprintf(stderr, "full_sqp_cold_starts: %s must be an integer in 0..%ld (got '%s')\n", names[i - 1], hi[i - 1],
                   argv[i]);
      return 2;
    }
  }
  std::vector<test::EnvelopeStart> starts = test::envelope_starts();
  starts.push_back({"reference", test::envelope_state(100, 600, 1.04, 0, 0, 0)});
  test::Lcg rng(static_cast<std::uint64_t>(seed));
  for (long i = 0; i < random; ++i)
    starts.push_back({"seed" + std::to_string(seed) + "_" + std::to_string(i), test::random_envelope_state(rng)});

  const mpc::OcpConfig<T> cfg = mpc::landing_config<T>();
  auto solver = std::make_unique<Solver>();
  int converged = 0;
  std::vector<double> its, ms_all;
  for (const test::EnvelopeStart& start : starts) {
    solver->configure(cfg, mpc::SqpSettings<T>{});
    const Solver::State x0 = Solver::Model::augment(start.state, model::Input<T>::Zero());  // nothing in flight
    solver->cold_start(x0);
    const auto t0 = std::chrono::steady_clock::now();
    const mpc::SqpStatus status = solver->solve(x0, static_cast<int>(iterations));
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const mpc::SqpStats<T>& st = solver->stats();
    const auto& x = start.state;
    std::printf("%-30s [%7.2f %7.2f %6.3f %6.2f %6.2f %6.3f] %-18s %4d it  KKT %.2e  corr %4d  soc %4d/%4d  J %.6e  %7.1f ms\n",
                start.name.c_str(), x[0], x[1], x[2], x[3], x[4], x[5], mpc::to_string(status), st.sqp_iterations,
                st.kkt, st.hessian_corrections, st.second_order_accepted, st.second_order_corrections, st.objective, ms);
    ms_all.push_back(ms);
    if (status == mpc::SqpStatus::Solved) {
      ++converged;
      its.push_back(st.sqp_iterations);
    }
  }
  std::printf("converged %d of %zu (cap %ld); iterations of the converged: median %.0f, max %.0f; wall time median %.1f ms, max %.1f ms\n",
              converged, starts.size(), iterations, median(its), its.empty() ? 0.0 : *std::max_element(its.begin(), its.end()),
              median(ms_all), *std::max_element(ms_all.begin(), ms_all.end()));
  return 0;
}
