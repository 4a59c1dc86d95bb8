// QP-solver timing on a fixed landing-like test QP: tests/qp/qp_test_problems.hpp's landing_ocp (the hover
// linearization of the vehicle, nx = 6, nu = 2, N = 100, NBX = 2, NG = 2; landing_ocp is written for exactly
// these sizes). It is not the flight QP, mpc::LandingOcpDims::Qp (nx = 8 with the previous inputs, NG = 5),
// whose Riccati factorization, IPM iterations and solves rocket_microbench times (docs/performance.md). Not a
// test: prints time per Riccati factorization + solve, per IPM iteration and per solve (cold and warm), and
// iteration counts, and the solver's and solution's sizeof for both the test QP and the flight QP. Build in
// Release (-O3) for meaningful numbers.
//   qp_timing [repetitions]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "firmware/mpc/ocp_dims.hpp"
#include "firmware/qp/ipm.hpp"
#include "firmware/qp/qp_dims.hpp"
#include "firmware/qp/riccati.hpp"
#include "tests/qp/qp_test_problems.hpp"

namespace {

using rocket::qp::OcpQpDims;
using Dims = OcpQpDims<6, 2, 100, 2, 2>;
using Clock = std::chrono::steady_clock;

// Median over `batches` of the mean time of `reps` calls of f, in microseconds.
template <typename F>
double median_us(int batches, int reps, F&& f) {
  std::vector<double> t;
  for (int b = 0; b < batches; ++b) {
    const auto t0 = Clock::now();
    for (int r = 0; r < reps; ++r) f();
    const auto t1 = Clock::now();
    t.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() / reps);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

volatile double g_sink = 0.0;

}  // namespace

int main(int argc, char** argv) {
  using namespace rocket::qp;
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 200;
  constexpr std::size_t Ns = 100;
  const auto data = std::make_unique<OcpQpData<double, Dims>>(test::landing_ocp<Dims>(test::reference_x0()));

  std::printf("QP timing, landing QP nx=%d nu=%d N=%d nbx=%d ng=%d, median of batches\n", Dims::nx, Dims::nu,
              Dims::horizon, Dims::nbx, Dims::ng);
  std::printf("sizeof(OcpQpIpm<double>) = %zu bytes, sizeof(OcpQpSolution<double>) = %zu bytes\n",
              sizeof(OcpQpIpm<double, Dims>), sizeof(OcpQpSolution<double, Dims>));
  using FlightQp = rocket::mpc::LandingOcpDims::Qp;
  std::printf("flight QP nx=%d nu=%d N=%d nbx=%d ng=%d: sizeof(OcpQpIpm<double>) = %zu bytes, "
              "sizeof(OcpQpSolution<double>) = %zu bytes\n",
              FlightQp::nx, FlightQp::nu, FlightQp::horizon, FlightQp::nbx, FlightQp::ng,
              sizeof(OcpQpIpm<double, FlightQp>), sizeof(OcpQpSolution<double, FlightQp>));

  // ---- Riccati alone (equality-constrained part of the landing QP)
  {
    auto ws = std::make_unique<RiccatiWorkspace<double, Dims>>();
    auto g = std::make_unique<std::array<Eigen::Matrix<double, 8, 1>, Ns + 1>>();
    auto z = std::make_unique<std::array<Eigen::Matrix<double, 8, 1>, Ns + 1>>();
    auto c = std::make_unique<std::array<Eigen::Matrix<double, 6, 1>, Ns>>();
    auto pi = std::make_unique<std::array<Eigen::Matrix<double, 6, 1>, Ns>>();
    riccati_load(*data, *ws, *g, *c);
    const double t_fact = median_us(21, reps * 5, [&] {
      riccati_factorize(*ws, 1e-10);
      g_sink = g_sink + ws->P[1](0, 0);
    });
    const double t_solve = median_us(21, reps * 5, [&] {
      riccati_solve(*ws, *g, *c, data->x0, *z, *pi);
      g_sink = g_sink + (*z)[Ns](0);
    });
    const double t_both = median_us(21, reps * 5, [&] {
      riccati_factorize(*ws, 1e-10);
      riccati_solve(*ws, *g, *c, data->x0, *z, *pi);
      g_sink = g_sink + (*z)[Ns](0);
    });
    std::printf("riccati: factorization %.2f us, solve (one rhs) %.2f us, factorization+solve %.2f us\n", t_fact,
                t_solve, t_both);
  }

  // ---- Structured IPM
  {
    auto ipm = std::make_unique<OcpQpIpm<double, Dims>>();
    auto sol = std::make_unique<OcpQpSolution<double, Dims>>();
    auto settings = default_settings<double>();
    QpStatus st = ipm->solve(*data, settings, *sol);
    const int cold_it = sol->iterations;
    const double t_cold = median_us(11, reps, [&] {
      st = ipm->solve(*data, settings, *sol);
      g_sink = g_sink + sol->u[0](0);
    });
    std::printf("ipm cold start: %s, %d iterations, %.1f us per solve, %.2f us per iteration\n", to_string(st),
                cold_it, t_cold, t_cold / cold_it);

    // receding horizon: one closed-loop step, shifted warm start vs cold start
    auto d1 = std::make_unique<OcpQpData<double, Dims>>(*data);
    auto sol0 = std::make_unique<OcpQpSolution<double, Dims>>(*sol);
    int cold_sum = 0, warm_sum = 0;
    double t_warm_sum = 0.0, t_cold_sum = 0.0;
    const int steps = 20;
    for (int k = 0; k < steps; ++k) {
      d1->x0 = d1->A[0] * d1->x0 + d1->B[0] * sol0->u[0] + d1->b[0];
      sol0->shift();
      settings.warm_start = true;
      auto wsol = std::make_unique<OcpQpSolution<double, Dims>>(*sol0);
      const double tw = median_us(5, std::max(1, reps / 4), [&] {
        *wsol = *sol0;
        st = ipm->solve(*d1, settings, *wsol);
      });
      const int warm_it = wsol->iterations;
      settings.warm_start = false;
      auto csol = std::make_unique<OcpQpSolution<double, Dims>>();
      const double tc = median_us(5, std::max(1, reps / 4), [&] { st = ipm->solve(*d1, settings, *csol); });
      cold_sum += csol->iterations;
      warm_sum += warm_it;
      t_warm_sum += tw;
      t_cold_sum += tc;
      *sol0 = *wsol;
    }
    std::printf("receding horizon, %d steps: cold %.1f iterations / %.1f us per solve, warm (shifted primal+dual) "
                "%.1f iterations / %.1f us per solve\n",
                steps, double(cold_sum) / steps, t_cold_sum / steps, double(warm_sum) / steps, t_warm_sum / steps);
  }
  return g_sink == 12345.0 ? 1 : 0;
}
