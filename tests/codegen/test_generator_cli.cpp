// codegen/generate.py command line: strict mission schema (errors name the full key path, exit
// code 2), defaults of optional keys, deterministic output without absolute paths.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

const std::string kPython = ROCKET_CODEGEN_PYTHON;

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// "" when equal, else the first differing line of each (keeps failure output short).
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool ga = static_cast<bool>(std::getline(sa, la));
    const bool gb = static_cast<bool>(std::getline(sb, lb));
    if (!ga && !gb) return a == b ? "" : "trailing newline differs";
    if (!ga || !gb || la != lb) {
      return "line " + std::to_string(line) + ":\n  ours:   " + (ga ? la : "<eof>") +
             "\n  theirs: " + (gb ? lb : "<eof>");
    }
  }
}

// True if `text` has a line "<value>,  // <field>" (any padding before the comment).
bool has_field(const std::string& text, const std::string& value, const std::string& field) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto pos = line.find("// " + field);
    if (pos == std::string::npos || line.substr(pos + 3) != field) continue;
    std::string code = line.substr(0, pos);
    code.erase(0, code.find_first_not_of(' '));
    code.erase(code.find_last_not_of(' ') + 1);
    if (code == value + ",") return true;
  }
  return false;
}

// The text without its "// Generated from <mission> by ..." line.
std::string without_source_line(const std::string& text) {
  const auto pos = text.find("// Generated from ");
  if (pos == std::string::npos) return text;
  return text.substr(0, pos) + text.substr(text.find('\n', pos) + 1);
}

std::string quote(const std::string& s) { return "'" + s + "'"; }

struct GeneratorRun {
  int exit_code = -1;
  std::string err;
  std::string out;
};

class CodegenCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (kPython.empty()) {
      GTEST_SKIP() << "no python3 with tomllib and sympy found at configure time "
                      "(apt-get install python3-sympy)";
    }
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(ROCKET_TEST_TMPDIR) / info->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    reference_ = read_file(ROCKET_REFERENCE_MISSION);
    ASSERT_FALSE(reference_.empty());
  }

  // The reference mission with the line that sets `key` in table `section` ("" = top level)
  // replaced by `replacement` (the key must be set exactly once there). Line-based so that the
  // tests do not depend on the values in reference.toml.
  std::string edited(const std::string& section, const std::string& key,
                     const std::string& replacement) const {
    std::istringstream in(reference_);
    std::string line;
    std::string current;
    std::string text;
    int hits = 0;
    while (std::getline(in, line)) {
      if (!line.empty() && line[0] == '[') {
        current = line.substr(1, line.find(']') - 1);
      } else if (current == section && line.rfind(key, 0) == 0 && line.size() > key.size() &&
                 (line[key.size()] == ' ' || line[key.size()] == '=')) {
        ++hits;
        line = replacement;
      }
      text += line + "\n";
    }
    EXPECT_EQ(hits, 1) << "key '" << key << "' of [" << section << "] in reference.toml";
    return text;
  }

  // The reference mission with the value of `section`.`key` replaced.
  std::string with_value(const std::string& section, const std::string& key, const std::string& value) const {
    return edited(section, key, key + " = " + value);
  }

  // The mission `text` without table `section` (its header and key lines).
  static std::string without_section(const std::string& text, const std::string& section) {
    std::istringstream in(text);
    std::string line;
    std::string out;
    bool inside = false;
    while (std::getline(in, line)) {
      if (!line.empty() && line[0] == '[') inside = line.substr(1, line.find(']') - 1) == section;
      if (!inside) out += line + "\n";
    }
    return out;
  }

  // The reference mission with `header` ("[...]" line) replaced by `replacement`.
  std::string with_header(const std::string& header, const std::string& replacement) const {
    const auto pos = reference_.find("\n" + header + " ");
    const auto pos2 = reference_.find("\n" + header + "\n");
    const auto at = pos != std::string::npos ? pos : pos2;
    EXPECT_NE(at, std::string::npos) << header;
    std::string text = reference_;
    if (at != std::string::npos) text.replace(at + 1, header.size(), replacement);
    return text;
  }

  GeneratorRun generate(const std::string& mission_text, const std::string& out_name = "out") {
    const fs::path mission = dir_ / "mission.toml";
    write_file(mission, mission_text);
    return generate_file(mission, out_name);
  }

  GeneratorRun generate_file(const fs::path& mission, const std::string& out_name = "out") {
    const fs::path out = dir_ / out_name;
    const std::string cmd = quote(kPython) + " -B " + quote(ROCKET_GENERATE_PY) + " --mission " +
                            quote(mission.string()) + " --out " + quote(out.string()) + " >" +
                            quote((dir_ / "stdout.txt").string()) + " 2>" +
                            quote((dir_ / "stderr.txt").string());
    const int status = std::system(cmd.c_str());
    GeneratorRun run;
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.err = read_file(dir_ / "stderr.txt");
    run.out = read_file(dir_ / "stdout.txt");
    return run;
  }

  // The generated kLandingFormulation initializer (text).
  std::string landing_block(const std::string& out_name = "out") const {
    const std::string text = read_file(dir_ / out_name / "mission_constants.hpp");
    const auto pos = text.find("kLandingFormulation{");
    EXPECT_NE(pos, std::string::npos);
    return text.substr(pos, text.find("};", pos) - pos);
  }

  void expect_rejected(const std::string& mission_text, const std::string& message) {
    const GeneratorRun run = generate(mission_text);
    EXPECT_EQ(run.exit_code, 2) << run.err;
    EXPECT_NE(run.err.find((dir_ / "mission.toml").string() + ": "), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(message), std::string::npos) << "stderr was:\n" << run.err;
    EXPECT_FALSE(fs::exists(dir_ / "out" / "rocket_dims.hpp")) << "nothing is written on error";
  }

  fs::path dir_;
  std::string reference_;
};

TEST_F(CodegenCli, CopyOfReferenceGivesTheCheckedInHeaders) {
  const GeneratorRun a = generate(reference_, "a");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const GeneratorRun b = generate(reference_, "b");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  for (const char* name : {"rocket_dims.hpp", "rocket_dynamics.hpp", "mission_constants.hpp"}) {
    const std::string ours = read_file(dir_ / "a" / name);
    EXPECT_EQ(first_difference(ours, read_file(dir_ / "b" / name)), "") << name << " is not deterministic";
    EXPECT_EQ(ours.find(dir_.string()), std::string::npos) << name << " contains an absolute path";
    EXPECT_EQ(ours.find(fs::path(ROCKET_GENERATED_DIR).parent_path().parent_path().string()),
              std::string::npos)
        << name << " contains the repository path";
    // Same mission bytes and generator => same hash and content; only the source label differs
    // (outside the repository the file is named by its base name).
    const std::string checked_in = read_file(fs::path(ROCKET_GENERATED_DIR) / name);
    ASSERT_NE(checked_in.find("// Generated from codegen/missions/reference.toml by"), std::string::npos)
        << name;
    EXPECT_EQ(first_difference(without_source_line(ours), without_source_line(checked_in)), "") << name;
  }
}

TEST_F(CodegenCli, UnknownKeyIsAnErrorNamingTheFullPath) {
  expect_rejected(edited("formulation.landing", "horizon", "horizn = 100"),
                  "unknown key 'formulation.landing.horizn'");
  const GeneratorRun run = generate(edited("formulation.landing", "horizon", "horizn = 100"));
  EXPECT_NE(run.err.find("(did you mean 'horizon'?)"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("missing required key 'formulation.landing.horizon'"), std::string::npos) << run.err;
}

TEST_F(CodegenCli, UnknownTableIsAnError) {
  expect_rejected(reference_ + "\n[wind]\nspeed = 3.0\n", "unknown key 'wind'");
  expect_rejected(with_header("[vehicle]", "[vehicle]\ncolour = 1"), "unknown key 'vehicle.colour'");
  expect_rejected(with_header("[formulation.landing]", "[formulation.hover]"),
                  "unknown key 'formulation.hover'");
}

TEST_F(CodegenCli, WrongTypeIsAnErrorNamingTheKey) {
  expect_rejected(with_value("vehicle", "mass", "\"heavy\""),
                  "key 'vehicle.mass' must be a number, got string \"heavy\"");
  expect_rejected(with_value("formulation.paper", "R", "[0.85, true]"),
                  "key 'formulation.paper.R[1]' must be a number, got boolean true");
  expect_rejected(with_value("formulation.paper", "horizon", "5.5"),
                  "key 'formulation.paper.horizon' must be an integer, got float 5.5");
  expect_rejected(with_value("", "name", "42"), "key 'name' must be a string, got integer 42");
  expect_rejected(with_value("target", "x", "[400.0]"), "key 'target.x' must be a number, got array");
}

TEST_F(CodegenCli, MalformedValueIsAnErrorNamingTheKey) {
  expect_rejected(with_value("initial", "state", "[100.0, 600.0, 1.04, 0.0, 0.0]"),
                  "key 'initial.state' must have exactly 6 elements, got 5");
  expect_rejected(with_value("vehicle", "mass", "-1.0"), "key 'vehicle.mass' must be > 0.0");
  expect_rejected(with_value("formulation.landing", "substeps", "0"),
                  "key 'formulation.landing.substeps' must be >= 1");
  expect_rejected(with_value("formulation.landing", "interval", "nan"),
                  "key 'formulation.landing.interval' must be finite");
  expect_rejected(with_value("vehicle", "thrust_max", "-5.0"), "key 'vehicle.thrust_max' must be > 0.0");
  expect_rejected(with_value("formulation.landing", "thrust_floor", "600.0"),
                  "key 'formulation.landing.thrust_floor' must be < vehicle.thrust_max (600.0), got 600.0");
  expect_rejected(with_value("", "name", "\"has space\""), "key 'name' must be 1..64 characters");
}

TEST_F(CodegenCli, SyntaxErrorAndMissingFileAreErrors) {
  expect_rejected(reference_ + "\ngarbage = = 1\n", "TOML syntax error");
  const GeneratorRun run = generate_file(dir_ / "does-not-exist.toml");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("mission file not found"), std::string::npos) << run.err;
}

TEST_F(CodegenCli, AbsentOptionalConstraintKeysMeanDisabled) {
  // Drop every line that sets an optional constraint key.
  std::istringstream in(reference_);
  std::string text;
  std::string line;
  while (std::getline(in, line)) {
    bool optional = false;
    for (const char* key : {"y_ref", "ground_floor", "alpha_max", "sink_rate_gain", "sink_rate_min",
                            "glide_slope", "glide_offset", "lateral_speed_gain", "lateral_speed_min",
                            "lateral_speed_onset", "braking_gain", "braking_min", "braking_upper_gain",
                            "braking_upper_min", "braking_soft_l1", "braking_soft_l2", "soft_l1", "soft_l2",
                            "thrust_floor"}) {
      optional = optional || line.rfind(std::string(key) + " ", 0) == 0;
    }
    if (!optional) text += line + "\n";
  }
  const GeneratorRun run = generate(text);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string block = landing_block();
  EXPECT_TRUE(has_field(block, "0.0", "y_ref")) << block;
  EXPECT_TRUE(has_field(block, "false", "ground_floor_enabled")) << block;
  EXPECT_TRUE(has_field(block, "false", "alpha_bound_enabled")) << block;
  EXPECT_TRUE(has_field(block, "false", "sink_rate_enabled")) << block;
  EXPECT_TRUE(has_field(block, "0.0", "glide_slope")) << block;
  EXPECT_TRUE(has_field(block, "0.0", "lateral_speed_onset")) << block;
  EXPECT_TRUE(has_field(block, "1000.0", "soft_l1")) << block;
  EXPECT_TRUE(has_field(block, "1000.0", "soft_l2")) << block;
  EXPECT_TRUE(has_field(block, "0.0", "thrust_floor")) << block;
  EXPECT_TRUE(has_field(block, "0.0", "braking_upper_gain")) << block;
}

TEST_F(CodegenCli, GlideSlopeIsEmittedAsGiven) {
  GeneratorRun run = generate(with_value("formulation.landing", "glide_slope", "0.25"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::string block = landing_block();
  EXPECT_TRUE(has_field(block, "0.25", "glide_slope")) << block;
  run = generate(with_value("formulation.landing", "glide_slope", "0.0"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  block = landing_block();
  EXPECT_TRUE(has_field(block, "0.0", "glide_slope")) << block;
}

TEST_F(CodegenCli, IntegersAreAcceptedForRealsAndPlantDefaultsToVehicle) {
  const std::string text = without_section(with_value("vehicle", "mass", "42"), "plant");
  ASSERT_EQ(text.find("[plant]"), std::string::npos);
  const GeneratorRun run = generate(text);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string constants = read_file(dir_ / "out" / "mission_constants.hpp");
  const auto pos = constants.find("kPlant{");
  ASSERT_NE(pos, std::string::npos);
  EXPECT_TRUE(has_field(constants.substr(pos, 80), "42.0", "mass")) << constants.substr(pos, 80);
}

TEST_F(CodegenCli, CompileTimeSizesFollowTheMission) {
  const GeneratorRun run = generate(with_value("formulation.landing", "horizon", "40"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string dims = read_file(dir_ / "out" / "rocket_dims.hpp");
  EXPECT_NE(dims.find("struct LandingFormulationDims {\n  static constexpr int horizon = 40;"),
            std::string::npos)
      << dims;
}

}  // namespace
