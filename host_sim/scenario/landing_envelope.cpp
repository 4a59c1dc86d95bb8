#include "host_sim/scenario/landing_envelope.hpp"

#include "host_sim/common/format.hpp"

namespace rocket::sim {

std::string toml_float(double v) {
  std::string t = format_double(v);
  if (t.find_first_of(".eEn") == std::string::npos) t += ".0";  // "800" would read back as a TOML integer
  return t;
}

std::string initial_table(const StartBox& box) {
  static constexpr const char* kKeys[6] = {"x", "y", "alpha", "vx", "vy", "alpha_rate"};
  std::string out = "[initial]\n";
  for (std::size_t i = 0; i < 6; ++i) {
    out += std::string(kKeys[i]) + " = [" + toml_float(box.low[i]) + ", " + toml_float(box.high[i]) + "]\n";
  }
  return out;
}

}  // namespace rocket::sim
