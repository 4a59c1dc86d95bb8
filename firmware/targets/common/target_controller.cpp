// The one translation unit of a target build that compiles the flight controller (target_controller.hpp).
#include "firmware/targets/common/target_controller.hpp"

namespace rocket {
template class qp::OcpQpIpm<targets::Scalar, targets::TargetLandingDims::Qp>;
template class mpc::SqpSolver<targets::Scalar, targets::TargetLandingDims>;
template class app::FlightController<targets::Scalar, targets::TargetLandingDims>;
}  // namespace rocket
