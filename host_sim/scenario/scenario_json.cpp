#include "host_sim/scenario/scenario_json.hpp"

#include <sstream>
#include <string>
#include <type_traits>

#include "host_sim/scenario/scenario_schema.hpp"

namespace rocket::sim {

nlohmann::ordered_json scenario_to_json(const Scenario& s) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  out["name"] = s.name;
  visit_sections(s, [&out](const char* section, const auto& cfg) {
    nlohmann::ordered_json* table = &out;
    std::stringstream parts(section);
    std::string part;
    while (std::getline(parts, part, '.')) {
      table = &(*table)[part];
    }
    visit_fields(cfg, [table](const char* key, const auto& member, const Bounds&) {
      using M = std::decay_t<decltype(member)>;
      if constexpr (std::is_arithmetic_v<M>) {
        (*table)[key] = member;
      } else {
        nlohmann::ordered_json arr = nlohmann::ordered_json::array();
        for (Eigen::Index i = 0; i < member.size(); ++i) {
          arr.push_back(member(i));
        }
        (*table)[key] = arr;
      }
    });
  });
  return out;
}

}  // namespace rocket::sim
