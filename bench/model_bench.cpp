// Time per call of the discrete model (Google Benchmark). Reported, never asserted.
#include <benchmark/benchmark.h>

#include "firmware/model/continuous_model.hpp"
#include "firmware/model/rk4_integrator.hpp"
#include "firmware/model/vehicle_params.hpp"

namespace {

using namespace rocket::model;

template <typename T>
struct Inputs {
  State<T> s;
  Input<T> u;
  ModelParams<T> p;
  T h;
  Inputs() : p(model_parameters(reference_vehicle<T>())), h(T(0.1)) {
    s << T(100), T(600), T(1.04), T(-3), T(-20), T(0.1);
    u << T(350), T(0.1);
  }
};

template <typename T>
void BM_ContinuousJacobians(benchmark::State& state) {
  Inputs<T> in;
  State<T> f;
  StateJacobian<T> A;
  InputJacobian<T> B;
  for (auto _ : state) {
    benchmark::DoNotOptimize(in.s.data());
    continuous_jacobians(in.s, in.u, in.p, f, A, B);
    benchmark::DoNotOptimize(A.data());
    benchmark::DoNotOptimize(B.data());
    benchmark::DoNotOptimize(f.data());
  }
}

template <int M, typename T>
void BM_Rk4Step(benchmark::State& state) {
  Inputs<T> in;
  for (auto _ : state) {
    benchmark::DoNotOptimize(in.s.data());
    State<T> s_next = rk4_step<M>(in.s, in.u, in.p, in.h);
    benchmark::DoNotOptimize(s_next.data());
  }
}

template <int M, typename T>
void BM_Rk4StepWithSensitivities(benchmark::State& state) {
  Inputs<T> in;
  State<T> s_next;
  StateJacobian<T> A;
  InputJacobian<T> B;
  for (auto _ : state) {
    benchmark::DoNotOptimize(in.s.data());
    rk4_step_with_sensitivities<M>(in.s, in.u, in.p, in.h, s_next, A, B);
    benchmark::DoNotOptimize(s_next.data());
    benchmark::DoNotOptimize(A.data());
    benchmark::DoNotOptimize(B.data());
  }
}

template <int M, typename T>
void BM_Rk4StepWithSensitivitiesAB(benchmark::State& state) {
  Inputs<T> in;
  State<T> s_next;
  StateInputJacobian<T> AB;
  for (auto _ : state) {
    benchmark::DoNotOptimize(in.s.data());
    rk4_step_with_sensitivities<M>(in.s, in.u, in.p, in.h, s_next, AB);
    benchmark::DoNotOptimize(s_next.data());
    benchmark::DoNotOptimize(AB.data());
  }
}

template <int M, typename T>
void BM_Rk4LagrangianHessian(benchmark::State& state) {
  Inputs<T> in;
  State<T> mu;
  mu << T(1), T(-2), T(0.5), T(3), T(-1), T(2);
  StateInputHessian<T> H;
  for (auto _ : state) {
    benchmark::DoNotOptimize(in.s.data());
    rk4_step_lagrangian_hessian<M>(in.s, in.u, in.p, in.h, mu, H);
    benchmark::DoNotOptimize(H.data());
  }
}

BENCHMARK_TEMPLATE(BM_ContinuousJacobians, double);
BENCHMARK_TEMPLATE(BM_ContinuousJacobians, float);
BENCHMARK_TEMPLATE(BM_Rk4Step, 1, double);
BENCHMARK_TEMPLATE(BM_Rk4Step, 1, float);
BENCHMARK_TEMPLATE(BM_Rk4StepWithSensitivities, 1, double);
BENCHMARK_TEMPLATE(BM_Rk4StepWithSensitivities, 1, float);
BENCHMARK_TEMPLATE(BM_Rk4StepWithSensitivitiesAB, 1, double);
BENCHMARK_TEMPLATE(BM_Rk4StepWithSensitivitiesAB, 1, float);
BENCHMARK_TEMPLATE(BM_Rk4StepWithSensitivities, 3, double);
BENCHMARK_TEMPLATE(BM_Rk4StepWithSensitivities, 3, float);
BENCHMARK_TEMPLATE(BM_Rk4LagrangianHessian, 1, double);
BENCHMARK_TEMPLATE(BM_Rk4LagrangianHessian, 3, double);

}  // namespace

BENCHMARK_MAIN();
