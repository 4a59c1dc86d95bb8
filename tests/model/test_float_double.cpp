// float and double instantiations agree to float precision.
#include <gtest/gtest.h>

#include <random>

#include "firmware/model/continuous_model.hpp"
#include "firmware/model/rk4_integrator.hpp"
#include "tests/model/model_test_util.hpp"

namespace rocket::model::test {
namespace {

constexpr double kFloatTol = 1e-5;

struct FloatPoint {
  State<float> s;
  Input<float> u;
  ModelParams<float> p;
  EvalPoint d;  // the same point, exactly representable in float, as double
};

FloatPoint random_float_point(std::mt19937_64& rng) {
  const EvalPoint pt = random_point(rng);
  FloatPoint fp;
  fp.s = pt.s.cast<float>();
  fp.u = pt.u.cast<float>();
  fp.p = pt.p.cast<float>();
  fp.d.s = fp.s.cast<double>();
  fp.d.u = fp.u.cast<double>();
  fp.d.p = fp.p.cast<double>();
  return fp;
}

TEST(ModelFloatDouble, ContinuousModelAgrees) {
  std::mt19937_64 rng(31);
  for (int n = 0; n < 200; ++n) {
    const FloatPoint fp = random_float_point(rng);
    State<float> ff;
    StateJacobian<float> Af;
    InputJacobian<float> Bf;
    continuous_jacobians(fp.s, fp.u, fp.p, ff, Af, Bf);
    State<double> fd;
    StateJacobian<double> Ad;
    InputJacobian<double> Bd;
    continuous_jacobians(fp.d.s, fp.d.u, fp.d.p, fd, Ad, Bd);
    ASSERT_LE(max_rel_error(ff, fd), kFloatTol) << n;
    ASSERT_LE(max_rel_error(Af, Ad), kFloatTol) << n;
    ASSERT_LE(max_rel_error(Bf, Bd), kFloatTol) << n;
    ASSERT_LE(max_rel_error(continuous_dynamics(fp.s, fp.u, fp.p), fd), kFloatTol) << n;
  }
}

template <int M>
void check_rk4(unsigned seed) {
  std::mt19937_64 rng(seed);
  for (int n = 0; n < 200; ++n) {
    const FloatPoint fp = random_float_point(rng);
    const float h = 0.1f;
    State<float> sf;
    StateJacobian<float> Af;
    InputJacobian<float> Bf;
    rk4_step_with_sensitivities<M>(fp.s, fp.u, fp.p, h, sf, Af, Bf);
    State<double> sd;
    StateJacobian<double> Ad;
    InputJacobian<double> Bd;
    rk4_step_with_sensitivities<M>(fp.d.s, fp.d.u, fp.d.p, static_cast<double>(h), sd, Ad, Bd);
    ASSERT_LE(max_rel_error(sf, sd), kFloatTol) << n;
    ASSERT_LE(max_rel_error(Af, Ad), kFloatTol) << n;
    ASSERT_LE(max_rel_error(Bf, Bd), kFloatTol) << n;
    ASSERT_LE(max_rel_error(rk4_step<M>(fp.s, fp.u, fp.p, h), sd), kFloatTol) << n;

    State<float> muf;
    muf << 1.0f, -2.0f, 0.5f, 3.0f, -1.0f, 2.0f;
    const StateInputHessian<float> Hf = rk4_step_lagrangian_hessian<M>(fp.s, fp.u, fp.p, h, muf);
    const StateInputHessian<double> Hd = rk4_step_lagrangian_hessian<M>(
        fp.d.s, fp.d.u, fp.d.p, static_cast<double>(h), muf.cast<double>().eval());
    ASSERT_LE(max_rel_error(Hf, Hd), kFloatTol) << n;
  }
}

TEST(ModelFloatDouble, Rk4OneSubstepAgrees) { check_rk4<1>(41); }
TEST(ModelFloatDouble, Rk4ThreeSubstepsAgree) { check_rk4<3>(42); }

}  // namespace
}  // namespace rocket::model::test
