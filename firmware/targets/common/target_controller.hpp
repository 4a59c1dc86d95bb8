#pragma once
// The flight controller of the target formulation (FlightController<Scalar, TargetLandingDims> with its
// SqpSolver and OcpQpIpm; Scalar is float on the Cortex-M4F build, double elsewhere), compiled once per
// target build in target_controller.cpp and linked into every image of that build. Included by the
// images' own sources: the declarations keep them from compiling the controller again; its
// ROCKET_NOINLINE entry points are calls into target_controller.cpp.
#include "firmware/app/flight_controller.hpp"
#include "firmware/targets/common/target_formulation.hpp"
#include "firmware/targets/common/target_scalar.hpp"

namespace rocket {
extern template class qp::OcpQpIpm<targets::Scalar, targets::TargetLandingDims::Qp>;
extern template class mpc::SqpSolver<targets::Scalar, targets::TargetLandingDims>;
extern template class app::FlightController<targets::Scalar, targets::TargetLandingDims>;
}  // namespace rocket
