// Compile-time sizes of the firmware formulations, as seen by the host scenario checks.
#pragma once

#include "firmware/generated/rocket_dims.hpp"
#include "firmware/mpc/ocp_dims.hpp"

namespace rocket::sim {

inline constexpr int kCompiledPaperHorizon = gen::PaperFormulationDims::horizon;
inline constexpr int kCompiledPaperSubsteps = gen::PaperFormulationDims::substeps;
inline constexpr int kCompiledLandingHorizon = gen::LandingFormulationDims::horizon;
inline constexpr int kCompiledLandingSubsteps = gen::LandingFormulationDims::substeps;
// Previous-input states (the last nr inputs have an input-rate cost; mpc/ocp_model.hpp).
inline constexpr int kCompiledPaperRateStates = mpc::PaperOcpDims::nr;
inline constexpr int kCompiledLandingRateStates = mpc::LandingOcpDims::nr;
inline constexpr int kCompiledPaperRows = mpc::PaperOcpDims::ng;      // general rows per stage (mpc/ocp_dims.hpp)
inline constexpr int kCompiledLandingRows = mpc::LandingOcpDims::ng;

// How to change a compile-time size (appended to the mismatch error).
inline constexpr char kRegenerateHint[] =
    "set it in the mission file codegen/missions/reference.toml, then run "
    "`cmake --build <build> --target regenerate` and rebuild";

}  // namespace rocket::sim
