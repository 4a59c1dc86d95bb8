// summary.json of a campaign (docs/cli.md): computed from the rows only, so the merge of shards gives the
// single-process summary bit for bit. Wall-clock figures are not in it (timing.json).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host_sim/montecarlo/run_row.hpp"

namespace rocket::sim::mc {

// What identifies a campaign run (recorded by every shard in shard.json; merge requires them equal).
struct CampaignIdentity {
  std::string campaign;         // campaign name
  std::string campaign_source;  // "built-in" or the file path given
  std::string campaign_hash;    // FNV-1a 64 of the campaign file's bytes, hex
  std::string fingerprint;      // of the rocketsim binary (fingerprint.hpp)
  std::uint64_t seed = 0;
  std::int64_t runs = 0;  // runs of the whole campaign (all shards)
  std::string controller;
  std::string plant;
};

nlohmann::ordered_json identity_to_json(const CampaignIdentity& id);
CampaignIdentity identity_from_json(const nlohmann::json& j);  // throws std::runtime_error on a missing field

// rows: every run of the campaign, sorted by run index.
nlohmann::ordered_json campaign_summary(const CampaignIdentity& id, const std::vector<RunRow>& rows);

}  // namespace rocket::sim::mc
