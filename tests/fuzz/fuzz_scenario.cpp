// libFuzzer harness: the scenario-file parser (host_sim/scenario/) on arbitrary text. Any input either parses
// to a scenario that passes validate() and survives a TOML round trip unchanged, or throws ScenarioError with a
// one-line message; nothing else (no crash, no other exception).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "host_sim/scenario/scenario_error.hpp"
#include "host_sim/scenario/scenario_loader.hpp"
#include "host_sim/scenario/scenario_toml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const rocket::sim::Scenario s = rocket::sim::parse_scenario(text, "fuzz.toml");
    rocket::sim::validate(s);
    if (!(rocket::sim::parse_scenario(rocket::sim::scenario_to_toml(s), "again.toml") == s)) {
      std::abort();
    }
  } catch (const rocket::sim::ScenarioError& e) {
    if (std::string(e.what()).find('\n') != std::string::npos) {
      std::abort();  // messages are one line
    }
  }
  return 0;
}
