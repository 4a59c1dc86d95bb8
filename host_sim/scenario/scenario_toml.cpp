#include "host_sim/scenario/scenario_toml.hpp"

#include <cstdio>
#include <sstream>
#include <type_traits>

#include "host_sim/scenario/scenario_schema.hpp"

namespace rocket::sim {
namespace {

// 17 significant digits, always with a '.' or an exponent (a TOML float).
std::string toml_double(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) {
    s += ".0";
  }
  return s;
}

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      q += '\\';
    }
    q += c;
  }
  return q + "\"";
}

template <class M>
std::string value_text(const M& m) {
  if constexpr (std::is_same_v<M, bool>) {
    return m ? "true" : "false";
  } else if constexpr (std::is_same_v<M, double>) {
    return toml_double(m);
  } else if constexpr (std::is_integral_v<M>) {
    return std::to_string(m);
  } else {  // Vec2 / Vec6
    std::string s = "[";
    for (int i = 0; i < m.size(); ++i) {
      s += (i == 0 ? "" : ", ") + toml_double(m(i));
    }
    return s + "]";
  }
}

}  // namespace

std::string scenario_to_toml(const Scenario& s) {
  std::ostringstream out;
  out << "name = " << quoted(s.name) << "\n";
  visit_sections(s, [&out](const char* section, const auto& cfg) {
    out << "\n[" << section << "]\n";
    visit_fields(cfg, [&out](const char* key, const auto& member, const auto&...) {
      out << key << " = " << value_text(member) << "\n";
    });
  });
  return out.str();
}

}  // namespace rocket::sim
