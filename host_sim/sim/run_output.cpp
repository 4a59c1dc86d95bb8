#include "host_sim/sim/run_output.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "host_sim/scenario/scenario_json.hpp"
#include "host_sim/sim/csv_log.hpp"

namespace rocket::sim {

nlohmann::ordered_json summary_json(const Scenario& scenario, const SimulationResult& result) {
  nlohmann::ordered_json j = to_json(result.report);
  j["scenario_config"] = scenario_to_json(scenario);
  return j;
}

namespace {

template <class Writer>
void write_file(const std::filesystem::path& path, Writer&& writer) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw std::runtime_error(path.string() + ": cannot open for writing: " + std::strerror(errno));
  }
  writer(out);
  out.flush();
  if (!out) {
    throw std::runtime_error(path.string() + ": write failed");
  }
}

}  // namespace

PlotResult write_run_outputs(const std::string& dir, const Scenario& scenario, const SimulationResult& result,
                             const PlotCommand& plots) {
  const std::filesystem::path root(dir);
  std::error_code ec;
  std::filesystem::create_directories(root, ec);
  if (ec || !std::filesystem::is_directory(root)) {
    throw std::runtime_error(dir + ": cannot create output directory" + (ec ? ": " + ec.message() : std::string()));
  }
  write_file(root / "log.csv", [&](std::ostream& out) { write_csv_log(out, result.log); });
  write_file(root / "summary.json", [&](std::ostream& out) { out << summary_json(scenario, result).dump(2) << '\n'; });
  // The data is on disk before the figures are attempted: a missing matplotlib costs the figures only.
  return write_run_plots(root.string(), plots);
}

}  // namespace rocket::sim
