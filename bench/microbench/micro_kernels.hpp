// Google Benchmark kernels of the controller, templated over the scalar and the OCP sizes; each
// translation unit registers one instantiation (micro_f64.cpp, micro_f32.cpp, micro_sweep.cpp).
//
// Names: <prec>/<kernel>/t:<s>  (prec f64 | f32; t: the reference-landing tick the data comes from) and
// sweep/<kernel>/N:<horizon>. All QPs, states and factorizations come from fly_reference().
#pragma once

#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "firmware/model/continuous_model.hpp"
#include "firmware/model/rk4_integrator.hpp"
#include "firmware/qp/ipm.hpp"
#include "firmware/qp/riccati.hpp"
#include "bench/microbench/reference_samples.hpp"

namespace rocket::microbench {

// Flops of one riccati_factorize() (firmware/qp/riccati.hpp), counted from its loop with nz = nx + nu, per
// stage k = N-1..0:
//   PBA = P_{k+1} BA_k              nx nz (2 nx - 1)
//   M_x. = H_x. + A_k' PBA          nx nz (2 nx)                  (x-rows, all columns; with the addition)
//   M_uu = R_k + B_k' PBA_u         nu nu (2 nx)
//   Cholesky of M_uu (nu x nu)      sum_j [2j + 2 + (nu-1-j)(2j+1)]  (incl. nu sqrt and nu divisions)
//   L21 = M_xu L^-T, K' = -L21 L^-1 2 [nx nu (nu-1) + nu (nx + 1)]   (sign flips not counted)
//   P_k = M_xx - L21 L21'           nx nx (2 nu)                  (k > 0 only; mirroring its lower triangle: 0)
// nx = 6, nu = 2: 528 + 576 + 48 + 7 + 52 + 144 = 1355 per stage; N = 100: 100 * 1355 - 144 = 135356.
constexpr long riccati_factorize_flops(int nx, int nu, int horizon) {
  const long nz = nx + nu;
  long chol = 0;
  for (int j = 0; j < nu; ++j) chol += 2L * j + 2 + static_cast<long>(nu - 1 - j) * (2L * j + 1);
  const long tri = 2L * (static_cast<long>(nx) * nu * (nu - 1) + static_cast<long>(nu) * (nx + 1));
  const long stage_common = static_cast<long>(nx) * nz * (2L * nx - 1) + (nx * nz + nu * nu) * (2L * nx) + chol + tri;
  const long stage_p = static_cast<long>(nx) * nx * (2L * nu);
  return horizon * stage_common + (horizon - 1) * stage_p;
}
static_assert(riccati_factorize_flops(6, 2, 1) == 1355 - 144, "per-stage count of the comment");
static_assert(riccati_factorize_flops(6, 2, 100) == 135356, "N = 100 count of the comment");

template <typename T, typename Dims>
struct KernelData {
  using Samples = std::vector<Sample<T, Dims>>;
  static const Samples& samples() {
    static const Samples s = fly_reference<T, Dims>(sample_times());
    return s;
  }
};

// The RTI QP of a sample exactly as SqpSolver::solve_qp() sets it up (data with x0, warm start from the
// shifted iterate and multipliers, RTI iteration cap and tolerance).
template <typename T, typename Dims>
struct QpCase {
  using QpDims = typename Dims::Qp;
  qp::OcpQpData<T, QpDims> data;
  qp::OcpQpSolution<T, QpDims> warm;
  qp::OcpQpSettings<T> settings;     // warm RTI settings
  qp::OcpQpSettings<T> cold;         // cold start, cold iteration cap
  model::Input<T> u0;                // the sample's first input

  explicit QpCase(const Sample<T, Dims>& s) {
    const auto& sv = *s.solver;
    constexpr std::size_t Ns = static_cast<std::size_t>(Dims::horizon);
    data = sv.qp_data();
    data.x0 = s.x_next;
    warm = sv.qp_solution();
    for (std::size_t k = 0; k <= Ns; ++k) warm.x[k] = sv.states()[k];
    warm.x[0] = s.x_next;
    for (std::size_t k = 0; k < Ns; ++k) warm.u[k] = sv.inputs()[k];
    u0 = sv.inputs()[0];
    settings = sv.settings().qp;
    settings.max_iterations = sv.settings().rti_qp_max_iterations;
    settings.warm_start = sv.has_duals();
    const T tol = sv.settings().rti_qp_tolerance;
    settings.tol_stationarity = settings.tol_equality = settings.tol_inequality = settings.tol_complementarity = tol;
    cold = settings;
    cold.warm_start = false;
    cold.max_iterations = sv.settings().cold_qp_max_iterations;
  }
};

template <typename T, typename Dims>
const Sample<T, Dims>& sample_for(const benchmark::State& st) {
  return sample_at(KernelData<T, Dims>::samples(), static_cast<double>(st.range(0)));
}

template <typename T, typename Dims>
void bm_model_eval(benchmark::State& st) {
  const auto& s = sample_for<T, Dims>(st);
  model::State<T> x = s.x_next.template head<model::kNx>();
  model::Input<T> u = s.solver->inputs()[0];
  const model::ModelParams<T> p = model::model_parameters(s.solver->config().vehicle);
  for (auto _ : st) {
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(u);
    model::State<T> f = model::continuous_dynamics(x, u, p);
    benchmark::DoNotOptimize(f);
  }
}

template <typename T, typename Dims>
void bm_model_jacobian(benchmark::State& st) {
  const auto& s = sample_for<T, Dims>(st);
  model::State<T> x = s.x_next.template head<model::kNx>();
  model::Input<T> u = s.solver->inputs()[0];
  const model::ModelParams<T> p = model::model_parameters(s.solver->config().vehicle);
  model::State<T> f;
  model::StateJacobian<T> A;
  model::InputJacobian<T> B;
  for (auto _ : st) {
    benchmark::DoNotOptimize(x);
    model::continuous_jacobians(x, u, p, f, A, B);
    benchmark::DoNotOptimize(f);
    benchmark::DoNotOptimize(A);
    benchmark::DoNotOptimize(B);
  }
}

template <typename T, typename Dims>
void bm_rk4_sens(benchmark::State& st) {
  const auto& s = sample_for<T, Dims>(st);
  model::State<T> x = s.x_next.template head<model::kNx>();
  model::Input<T> u = s.solver->inputs()[0];
  const model::ModelParams<T> p = model::model_parameters(s.solver->config().vehicle);
  const T h = s.solver->config().interval;
  model::State<T> xn;
  model::StateInputJacobian<T> AB;
  for (auto _ : st) {
    benchmark::DoNotOptimize(x);
    model::rk4_step_with_sensitivities<Dims::substeps>(x, u, p, h, xn, AB);
    benchmark::DoNotOptimize(xn);
    benchmark::DoNotOptimize(AB);
  }
  st.counters["substeps"] = Dims::substeps;
}

// The barrier-augmented factorization inputs at the last IPM iterate on the sample's QP.
template <typename T, typename Dims>
struct RiccatiCase {
  using QpDims = typename Dims::Qp;
  static constexpr std::size_t Ns = static_cast<std::size_t>(Dims::horizon);
  qp::RiccatiWorkspace<T, QpDims> ws;
  std::array<Eigen::Matrix<T, QpDims::nz, 1>, Ns + 1> g;
  std::array<Eigen::Matrix<T, QpDims::nx, 1>, Ns> c;
  std::array<Eigen::Matrix<T, QpDims::nz, 1>, Ns + 1> z;
  std::array<Eigen::Matrix<T, QpDims::nx, 1>, Ns> pi;
  typename mpc::SqpSolver<T, Dims>::State x0;  // OCP state
  T pivot_min;
  explicit RiccatiCase(const Sample<T, Dims>& s) {
    QpCase<T, Dims> q(s);
    auto ipm = std::make_unique<qp::OcpQpIpm<T, QpDims>>();
    (void)ipm->solve(q.data, q.settings, q.warm);
    ws = ipm->riccati_workspace();
    ipm->barrier_hessians(q.settings, ws.H);
    auto tmp = std::make_unique<qp::RiccatiWorkspace<T, QpDims>>();
    qp::riccati_load(q.data, *tmp, g, c);
    x0 = s.x_next;
    pivot_min = q.settings.regularization;
  }
};

template <typename T, typename Dims>
void bm_riccati_factorize_on(benchmark::State& st, const Sample<T, Dims>& s) {
  auto rc = std::make_unique<RiccatiCase<T, Dims>>(s);
  for (auto _ : st) {
    benchmark::DoNotOptimize(rc->ws.H[0].data());
    const int fb = qp::riccati_factorize(rc->ws, rc->pivot_min);
    benchmark::DoNotOptimize(fb);
    benchmark::ClobberMemory();
  }
  const double flops = static_cast<double>(riccati_factorize_flops(Dims::nx, Dims::nu, Dims::horizon));
  st.counters["flops"] = flops;
  st.counters["FLOPS"] = benchmark::Counter(flops, benchmark::Counter::kIsIterationInvariantRate);
}

template <typename T, typename Dims>
void bm_riccati_factorize(benchmark::State& st) {
  bm_riccati_factorize_on<T, Dims>(st, sample_for<T, Dims>(st));
}

template <typename T, typename Dims>
void bm_riccati_solve(benchmark::State& st) {
  auto rc = std::make_unique<RiccatiCase<T, Dims>>(sample_for<T, Dims>(st));
  (void)qp::riccati_factorize(rc->ws, rc->pivot_min);
  for (auto _ : st) {
    benchmark::DoNotOptimize(rc->g[0].data());
    qp::riccati_solve(rc->ws, rc->g, rc->c, rc->x0, rc->z, rc->pi);
    benchmark::DoNotOptimize(rc->z[0].data());
    benchmark::ClobberMemory();
  }
}

// A warm-started IPM on the sample's QP capped at exactly k = range(1) iterations (all tolerances 0, so it
// never stops early unless the step fails): time / k includes the per-solve setup (load, warm start,
// residuals); the time of one iteration is the slope between k values (scripts/microbench_summary.py).
template <typename T, typename Dims>
void bm_ipm_iterations_on(benchmark::State& st, const Sample<T, Dims>& sample, int k) {
  using QpDims = typename Dims::Qp;
  auto q = std::make_unique<QpCase<T, Dims>>(sample);
  auto ipm = std::make_unique<qp::OcpQpIpm<T, QpDims>>();
  auto sol = std::make_unique<qp::OcpQpSolution<T, QpDims>>();
  qp::OcpQpSettings<T> s = q->settings;
  s.max_iterations = k;
  s.tol_stationarity = s.tol_equality = s.tol_inequality = s.tol_complementarity = T(0);
  int done = 0;
  for (auto _ : st) {
    *sol = q->warm;
    benchmark::DoNotOptimize(sol->x[0].data());
    const qp::QpStatus status = ipm->solve(q->data, s, *sol);
    benchmark::DoNotOptimize(status);
    done = sol->iterations;
  }
  st.counters["ipm_it"] = done;
  st.counters["per_ipm_it"] = benchmark::Counter(static_cast<double>(std::max(done, 1)),
                                                 benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
}

template <typename T, typename Dims>
void bm_ipm_iterations(benchmark::State& st) {
  bm_ipm_iterations_on<T, Dims>(st, sample_for<T, Dims>(st), static_cast<int>(st.range(1)));
}

// The whole RTI QP of the sample: warm (range(1) = 1, the tick's settings) or cold (0).
template <typename T, typename Dims>
void bm_qp(benchmark::State& st) {
  using QpDims = typename Dims::Qp;
  auto q = std::make_unique<QpCase<T, Dims>>(sample_for<T, Dims>(st));
  auto ipm = std::make_unique<qp::OcpQpIpm<T, QpDims>>();
  auto sol = std::make_unique<qp::OcpQpSolution<T, QpDims>>();
  const bool warm = st.range(1) != 0;
  const qp::OcpQpSettings<T>& s = warm ? q->settings : q->cold;
  int it = 0;
  for (auto _ : st) {
    *sol = q->warm;  // the cold start ignores the passed solution
    benchmark::DoNotOptimize(sol->x[0].data());
    const qp::QpStatus status = ipm->solve(q->data, s, *sol);
    benchmark::DoNotOptimize(status);
    it = sol->iterations;
  }
  st.counters["qp_it"] = it;
}

// Times call(solver) on a copy of the sample's solver, restored (untimed) before every call; after the loop,
// record(solver) sets the counters from the last call's statistics.
template <typename T, typename Dims, typename Call, typename Record>
void time_solver_call(benchmark::State& st, const Sample<T, Dims>& s, Call call, Record record) {
  auto solver = std::make_unique<mpc::SqpSolver<T, Dims>>(*s.solver);
  for (auto _ : st) {
    st.PauseTiming();
    *solver = *s.solver;
    st.ResumeTiming();
    benchmark::DoNotOptimize(call(*solver));
  }
  record(*solver);
}

template <typename T, typename Dims>
void count_qp_iterations(benchmark::State& st, const mpc::SqpSolver<T, Dims>& solver) {
  st.counters["qp_it"] = solver.stats().qp_iterations;
}

template <typename T, typename Dims>
void bm_prepare(benchmark::State& st) {
  const Sample<T, Dims>& s = sample_for<T, Dims>(st);
  time_solver_call(
      st, s, [&](mpc::SqpSolver<T, Dims>& solver) { return solver.prepare(s.solver->predicted_state()); },
      [&](const mpc::SqpSolver<T, Dims>& solver) { count_qp_iterations(st, solver); });
}

// feedback() on the prepared sample (the solver is restored, untimed, before every call).
template <typename T, typename Dims>
void bm_feedback(benchmark::State& st) {
  const Sample<T, Dims>& s = sample_for<T, Dims>(st);
  time_solver_call(
      st, s, [&](mpc::SqpSolver<T, Dims>& solver) { return solver.feedback(s.x_next); },
      [&](const mpc::SqpSolver<T, Dims>& solver) { count_qp_iterations(st, solver); });
}

// One RTI tick as the flight controller runs it: feedback(x), shift(tick), prepare(x_predicted) (here the
// plan's own state at the next tick).
template <typename T, typename Dims>
void bm_rti_tick(benchmark::State& st, const Sample<T, Dims>& s) {
  const T dt = static_cast<T>(1.0 / kTickRateHz);
  time_solver_call(
      st, s,
      [&](mpc::SqpSolver<T, Dims>& solver) {
        const mpc::SqpStatus fs = solver.feedback(s.x_next);
        benchmark::DoNotOptimize(fs);
        solver.shift(dt);
        return solver.prepare(solver.states()[0]);
      },
      [&](const mpc::SqpSolver<T, Dims>& solver) { count_qp_iterations(st, solver); });
}

// Full SQP to the KKT tolerance at the sample's next measurement: warm (range(1) = 1: from the shifted
// iterate and multipliers, as the full-SQP controller) or cold (0: cold_start() guess, as at power-up).
template <typename T, typename Dims>
void bm_full_sqp(benchmark::State& st, const Sample<T, Dims>& s, bool warm) {
  mpc::SqpStatus status = mpc::SqpStatus::Solved;
  time_solver_call(
      st, s,
      [&](mpc::SqpSolver<T, Dims>& solver) {
        if (!warm) solver.cold_start(s.x_next);
        status = solver.solve(s.x_next);
        return status;
      },
      [&](const mpc::SqpSolver<T, Dims>& solver) {
        st.counters["sqp_it"] = solver.stats().sqp_iterations;
        count_qp_iterations(st, solver);
        st.counters["solved"] = status == mpc::SqpStatus::Solved ? 1 : 0;
      });
}

// The kernels of one precision at the landing sizes, on every sample tick.
template <typename T, typename Dims>
void register_kernels(const std::string& prec) {
  const auto reg = [&](const std::string& name, void (*fn)(benchmark::State&)) {
    return benchmark::RegisterBenchmark((prec + "/" + name).c_str(), fn);
  };
  const auto each_t = [](benchmark::internal::Benchmark* b) {
    for (const double t : sample_times()) b->Arg(static_cast<long>(t));
    b->ArgName("t");
  };
  reg("model_eval", &bm_model_eval<T, Dims>)->Apply(each_t);
  reg("model_jacobian", &bm_model_jacobian<T, Dims>)->Apply(each_t);
  reg("rk4_sensitivities", &bm_rk4_sens<T, Dims>)->Apply(each_t);
  reg("riccati_factorize", &bm_riccati_factorize<T, Dims>)->Apply(each_t);
  reg("riccati_solve", &bm_riccati_solve<T, Dims>)->Apply(each_t);
  auto* ipm = reg("ipm_iterations", &bm_ipm_iterations<T, Dims>)->ArgNames({"t", "k"});
  for (const double t : sample_times()) {
    for (const int k : {0, 1, 5, 10}) ipm->Args({static_cast<long>(t), k});
  }
  auto* qpb = reg("qp", &bm_qp<T, Dims>)->ArgNames({"t", "warm"})->Unit(benchmark::kMicrosecond);
  for (const double t : sample_times()) {
    for (const int w : {1, 0}) qpb->Args({static_cast<long>(t), w});
  }
  reg("rti_prepare", &bm_prepare<T, Dims>)->Apply(each_t)->Unit(benchmark::kMicrosecond);
  reg("rti_feedback", &bm_feedback<T, Dims>)->Apply(each_t)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark((prec + "/rti_tick").c_str(), [](benchmark::State& st) {
    bm_rti_tick<T, Dims>(st, sample_for<T, Dims>(st));
  })->Apply(each_t)->Unit(benchmark::kMicrosecond);
  auto* full = benchmark::RegisterBenchmark((prec + "/full_sqp").c_str(), [](benchmark::State& st) {
    bm_full_sqp<T, Dims>(st, sample_for<T, Dims>(st), st.range(1) != 0);
  });
  full->ArgNames({"t", "warm"})->Unit(benchmark::kMillisecond);
  for (const double t : sample_times()) {
    for (const int w : {1, 0}) full->Args({static_cast<long>(t), w});
  }
}

// Horizon sweep at h = 0.1 s (the landing interval; N h seconds of look-ahead), sample t = 10 s of a
// closed-loop flight with this horizon: one RTI tick and one warm full SQP solve (their iteration counts
// differ between horizons), and the fixed-work kernels: 10 capped IPM iterations, one Riccati factorization.
template <typename T, typename Dims>
void register_sweep() {
  const std::string n = std::to_string(Dims::horizon);
  benchmark::RegisterBenchmark(("sweep/ipm_iterations_k10/N:" + n).c_str(), [](benchmark::State& st) {
    bm_ipm_iterations_on<T, Dims>(st, sample_at(KernelData<T, Dims>::samples(), 10.0), 10);
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark(("sweep/riccati_factorize/N:" + n).c_str(), [](benchmark::State& st) {
    bm_riccati_factorize_on<T, Dims>(st, sample_at(KernelData<T, Dims>::samples(), 10.0));
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark(("sweep/rti_tick/N:" + n).c_str(), [](benchmark::State& st) {
    bm_rti_tick<T, Dims>(st, sample_at(KernelData<T, Dims>::samples(), 10.0));
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark(("sweep/full_sqp/N:" + n).c_str(), [](benchmark::State& st) {
    bm_full_sqp<T, Dims>(st, sample_at(KernelData<T, Dims>::samples(), 10.0), true);
  })->Unit(benchmark::kMillisecond);
}

}  // namespace rocket::microbench
