// libFuzzer harness: the campaign-file parser (host_sim/montecarlo/campaign.cpp) on arbitrary text. Any input
// either parses to a campaign whose sampled runs are valid scenarios, or throws ScenarioError with a one-line
// message.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "host_sim/montecarlo/campaign.hpp"
#include "host_sim/montecarlo/sampler.hpp"
#include "host_sim/scenario/scenario_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const rocket::sim::mc::Campaign c = rocket::sim::mc::parse_campaign(text, "fuzz.toml");
    for (const std::int64_t i : {0, 1, 70}) {
      rocket::sim::validate(rocket::sim::mc::sample_run(c, 3, i).scenario);
    }
  } catch (const rocket::sim::ScenarioError& e) {
    if (std::string(e.what()).find('\n') != std::string::npos) {
      std::abort();
    }
  }
  return 0;
}
