#pragma once
// Compile-time sizes of one optimal-control formulation (one source of truth: the generated dims).

#include "firmware/generated/mission_constants.hpp"
#include "firmware/generated/rocket_dims.hpp"
#include "firmware/qp/qp_dims.hpp"

namespace rocket::mpc {

// N intervals of M RK4 substeps each; NBX bounded state components; NG general rows per stage; NR
// previous-input states (mpc/ocp_model.hpp: the last NR inputs' values of the previous interval, whose
// rates the cost penalises). RTI_REFINEMENT: the SQP holds the storage of the RTI refinement (a copy of its
// plan, duals and Riccati gains: SqpSettings::rti_refine_*); without it the preparation never refines.
template <int N, int M, int NBX, int NG, int NR = 0, bool RTI_REFINEMENT = true>
struct OcpDims {
  static constexpr bool rti_refinement = RTI_REFINEMENT;
  static constexpr int nr = NR;                       // previous-input states
  static constexpr int nx = gen::ModelDims::nx + NR;  // OCP state size: vehicle state + previous inputs
  static constexpr int nu = gen::ModelDims::nu;       // input size
  static constexpr int np = gen::ModelDims::np;  // model parameter count
  static constexpr int horizon = N;              // shooting intervals
  static constexpr int substeps = M;             // RK4 substeps per interval
  static constexpr int nbx = NBX;                // state bounds per stage
  static constexpr int ng = NG;                  // general constraint rows per stage
  using Qp = qp::OcpQpDims<nx, nu, N, NBX, NG>;
  static_assert(N >= 1 && M >= 1, "horizon and substeps must be positive");
  static_assert(NR >= 0 && NR <= gen::ModelDims::nu, "at most one previous-input state per input");
};

// Landing: bounds on height and attitude; rows for the descent rate (the sink-rate limit or the braking chord,
// mpc/ocp_qp_builder.hpp: set_descent_row) and the two glide-slope half-planes, and with 5 rows also the two
// sides of the lateral-speed limit (OcpConfig::lateral_speed_enabled()).
inline constexpr int kLandingStateBounds = 2;   // y >= floor, |alpha| <= alpha_max
inline constexpr int kLandingGeneralRows = 5;   // descent rate, cone left, cone right, +vx, -vx (the lateral-speed limit)
// Both previous inputs (the rate weights of either input are runtime settings; the mission weighs the nozzle's
// only). Also the faster layout with AVX: nx 8 (7 x 7 doubles are not a whole number of SIMD packets, so Eigen
// does not vectorize the Riccati blocks): 10 % less per IPM iteration than nx 7 on a random QP of these sizes.
// The flight targets' scalar FPUs carry the nozzle's only (targets/common/target_formulation.hpp).
inline constexpr int kLandingRateStates = 2;
using LandingOcpDims = OcpDims<gen::LandingFormulationDims::horizon, gen::LandingFormulationDims::substeps,
                               kLandingStateBounds, kLandingGeneralRows, kLandingRateStates>;

// The seed paper: input bounds only.
using PaperOcpDims = OcpDims<gen::PaperFormulationDims::horizon, gen::PaperFormulationDims::substeps, 0, 0>;

}  // namespace rocket::mpc
