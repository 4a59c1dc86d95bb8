// rocket_dims.hpp: compile-time sizes and index names
// Generated from codegen/missions/reference.toml by codegen/generate.py. DO NOT EDIT.
// To change it, edit the mission file or codegen/*.py and run
// `cmake --build <build> --target regenerate` (docs/adding-a-vehicle.md).
// inputs-sha256: e918b211f3ca1c5254eaece28bae22c08cd2b6089fe16fe8c088d6e4ca264e7b
// (SHA-256 over the mission file bytes and the generator sources codegen/*.py)
#pragma once

namespace rocket::gen {

// Sizes of the continuous model sdot = f(s, u; p).
struct ModelDims {
  static constexpr int nx = 6;  // states s = [x, y, alpha, vx, vy, alpha_rate]
  static constexpr int nu = 2;  // inputs u = [thrust, nozzle]
  static constexpr int np = 6;  // runtime model parameters p = [mass, length, gravity, d]
  static constexpr int nz = 8;  // z = [s; u], the variables of the Hessians
};

// Index into the state s.
enum StateIndex : int {
  kX = 0,          // x [m]
  kY = 1,          // y [m]
  kAlpha = 2,      // alpha [rad]
  kVx = 3,         // vx [m/s]
  kVy = 4,         // vy [m/s]
  kAlphaRate = 5,  // alpha_rate [rad/s]
};

// Index into the input u.
enum InputIndex : int {
  kThrust = 0,  // thrust [N]
  kNozzle = 1,  // nozzle [rad]
};

// Index into the model parameters p.
enum ParamIndex : int {
  kMass = 0,              // mass [kg]
  kLength = 1,            // length [m]
  kGravity = 2,           // gravity [m/s^2]
  kDisturbanceX = 3,      // disturbance_x [m/s^2]
  kDisturbanceY = 4,      // disturbance_y [m/s^2]
  kDisturbanceAlpha = 5,  // disturbance_alpha [rad/s^2]
};

// Compile-time sizes of the 'paper' formulation.
struct PaperFormulationDims {
  static constexpr int horizon = 5;   // N shooting intervals
  static constexpr int substeps = 1;  // M RK4 substeps per interval
};

// Compile-time sizes of the 'landing' formulation.
struct LandingFormulationDims {
  static constexpr int horizon = 100;  // N shooting intervals
  static constexpr int substeps = 1;   // M RK4 substeps per interval
};

// SHA-256 of the generator inputs (mission file bytes + codegen/*.py).
inline constexpr char kInputHash[] =
    "e918b211f3ca1c5254eaece28bae22c08cd2b6089fe16fe8c088d6e4ca264e7b";

}  // namespace rocket::gen
