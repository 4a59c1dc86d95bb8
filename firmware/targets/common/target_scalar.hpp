#pragma once
// Scalar type of the target-side programs: ROCKET_TARGET_FLOAT selects float (Cortex-M4F), else double.

namespace rocket::targets {
#if defined(ROCKET_TARGET_FLOAT)
using Scalar = float;
inline constexpr const char* kScalarName = "float";
#else
using Scalar = double;
inline constexpr const char* kScalarName = "double";
#endif
}  // namespace rocket::targets
