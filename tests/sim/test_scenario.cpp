// Scenario files: the reference mission parses to reference_scenario(); every kind of bad input is an error
// naming the file, the full key and (where known) line:column.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "firmware/generated/mission_constants.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/scenario/scenario_error.hpp"
#include "host_sim/scenario/scenario_json.hpp"
#include "host_sim/scenario/scenario_loader.hpp"
#include "host_sim/scenario/scenario_schema.hpp"

namespace rocket::sim {
namespace {

const std::string kSource = ROCKET_SOURCE_DIR;

// Parses `text` expecting a ScenarioError; returns it.
ScenarioError parse_error(const std::string& text) {
  try {
    parse_scenario(text, "scen.toml");
  } catch (const ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return ScenarioError(ScenarioErrorKind::Io, "", "", 0, 0, "none");
}

TEST(SimScenario, ReferenceTomlEqualsReferenceScenario) {
  const Scenario ref = reference_scenario();
  EXPECT_NO_THROW(validate(ref));
  const Scenario loaded = load_scenario(kSource + "/codegen/missions/reference.toml");
  EXPECT_TRUE(loaded == ref) << scenario_to_json(loaded).dump(1) << "\nvs\n" << scenario_to_json(ref).dump(1);
  // Spot checks (contract values of docs/cli.md; tunable weights are compared with the generated constants).
  EXPECT_EQ(loaded.name, "reference");
  EXPECT_EQ(loaded.vehicle.mass, 30.0);
  EXPECT_EQ(loaded.vehicle.nozzle_max, 0.4);
  EXPECT_EQ(loaded.initial.state(2), 1.04);
  EXPECT_EQ(loaded.target.x, 400.0);
  EXPECT_EQ(loaded.formulation.paper.horizon, 5);
  EXPECT_EQ(loaded.formulation.paper.Qf(2), gen::kPaperFormulation.Qf[2]);
  EXPECT_FALSE(loaded.formulation.paper.ground_floor_enabled);
  EXPECT_TRUE(loaded.formulation.landing.ground_floor_enabled);
  EXPECT_EQ(loaded.formulation.landing.y_ref, gen::kLandingFormulation.y_ref);
  EXPECT_EQ(loaded.simulation.t_max, loaded.touchdown.t_max);
}

TEST(SimScenario, EqualityDetectsEveryField) {
  const Scenario ref = reference_scenario();
  Scenario changed = ref;
  changed.disturbance.seed = 2;
  EXPECT_TRUE(changed != ref);
  changed = ref;
  changed.formulation.landing.Q(5) += 1.0;
  EXPECT_TRUE(changed != ref);
  changed = ref;
  changed.formulation.paper.alpha_bound_enabled = true;
  EXPECT_TRUE(changed != ref);
}

TEST(SimScenario, EmptyFileIsTheReference) { EXPECT_TRUE(parse_scenario("", "empty.toml") == reference_scenario()); }

TEST(SimScenario, PlantDefaultsToTheFilesVehicle) {
  const Scenario s = parse_scenario("[vehicle]\nmass = 40\nthrust_max = 800.5\n", "scen.toml");
  EXPECT_EQ(s.vehicle.mass, 40.0);  // an integer is accepted for a number
  EXPECT_EQ(s.plant.mass, 40.0);
  EXPECT_EQ(s.plant.thrust_max, 800.5);
  EXPECT_EQ(s.plant.length, reference_scenario().plant.length);

  const Scenario m = parse_scenario("[plant]\nmass = 33.0\nwidth = 2.0\n", "scen.toml");
  EXPECT_EQ(m.vehicle.mass, 30.0);
  EXPECT_EQ(m.plant.mass, 33.0);
  EXPECT_EQ(m.plant.width, 2.0);
  EXPECT_EQ(m.vehicle.width, 1.0);
}

TEST(SimScenario, SimulationTimeLimitDefaultsToTouchdownTimeLimit) {
  EXPECT_EQ(parse_scenario("[touchdown]\nt_max = 40.0\n", "s.toml").simulation.t_max, 40.0);
  const Scenario s = parse_scenario("[touchdown]\nt_max = 40.0\n[simulation]\nt_max = 50.0\n", "s.toml");
  EXPECT_EQ(s.touchdown.t_max, 40.0);
  EXPECT_EQ(s.simulation.t_max, 50.0);
}

TEST(SimScenario, HostSectionsParse) {
  const Scenario s = parse_scenario(
      "[simulation]\nrate_hz = 100\nplant_step = 0.0005\n"
      "[disturbance]\nwind_force = [2.0, -1.0]\nnoise_std = [0.1, 0.1, 0.0, 0.0, 0.0, 0.0]\nseed = 7\n"
      "delay_ticks = 2\nthrust_scale = 0.95\n",
      "s.toml");
  EXPECT_EQ(s.simulation.rate_hz, 100.0);
  EXPECT_EQ(s.simulation.plant_step, 0.0005);
  EXPECT_EQ(s.disturbance.wind_force(1), -1.0);
  EXPECT_EQ(s.disturbance.noise_std(0), 0.1);
  EXPECT_EQ(s.disturbance.seed, 7);
  EXPECT_EQ(s.disturbance.delay_ticks, 2);
  EXPECT_EQ(s.disturbance.thrust_scale, 0.95);
}

TEST(SimScenario, ConstraintValueKeyEnablesItUnlessFlagGiven) {
  const Scenario s = parse_scenario("[formulation.paper]\nground_floor = 1.5\nsink_rate_min = 0.2\n", "s.toml");
  EXPECT_TRUE(s.formulation.paper.ground_floor_enabled);
  EXPECT_EQ(s.formulation.paper.ground_floor, 1.5);
  EXPECT_TRUE(s.formulation.paper.sink_rate_enabled);
  EXPECT_FALSE(s.formulation.paper.alpha_bound_enabled);

  const Scenario off = parse_scenario(
      "[formulation.landing]\nground_floor_enabled = false\nalpha_max = 1.0\nalpha_bound_enabled = false\n", "s.toml");
  EXPECT_FALSE(off.formulation.landing.ground_floor_enabled);
  EXPECT_FALSE(off.formulation.landing.alpha_bound_enabled);
  EXPECT_EQ(off.formulation.landing.alpha_max, 1.0);
  EXPECT_TRUE(off.formulation.landing.sink_rate_enabled);
}

TEST(SimScenario, UnknownKeyNamesFullKeyAndPosition) {
  const ScenarioError e = parse_error("name = \"x\"\n[vehicle]\nmas = 3.0\n");
  EXPECT_EQ(e.kind(), ScenarioErrorKind::UnknownKey);
  EXPECT_EQ(e.key(), "vehicle.mas");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 1);
  EXPECT_EQ(std::string(e.what()), "scen.toml:3:1: unknown key 'vehicle.mas' (did you mean 'vehicle.mass'?)");
}

TEST(SimScenario, UnknownTablesAndTopLevelKeys) {
  EXPECT_EQ(parse_error("[vehical]\nmass = 3.0\n").key(), "vehical");
  EXPECT_EQ(parse_error("colour = 1\n").key(), "colour");
  const ScenarioError f = parse_error("[formulation.fancy]\nhorizon = 3\n");
  EXPECT_EQ(f.kind(), ScenarioErrorKind::UnknownKey);
  EXPECT_EQ(f.key(), "formulation.fancy");
  const ScenarioError dotted = parse_error("\"vehicle.mass\" = 3.0\n");
  EXPECT_EQ(dotted.kind(), ScenarioErrorKind::UnknownKey);
  // The first offending key in file order is reported.
  const ScenarioError first = parse_error("[vehicle]\nzzz = 1\n[target]\naaa = 2\n");
  EXPECT_EQ(first.key(), "vehicle.zzz");
}

TEST(SimScenario, WrongTypeNamesKey) {
  const ScenarioError e = parse_error("[vehicle]\nmass = \"heavy\"\n");
  EXPECT_EQ(e.kind(), ScenarioErrorKind::WrongType);
  EXPECT_EQ(e.key(), "vehicle.mass");
  EXPECT_EQ(std::string(e.what()), "scen.toml:2:8: vehicle.mass must be a number (got string \"heavy\")");

  const ScenarioError i = parse_error("[formulation.paper]\nhorizon = 5.0\n");
  EXPECT_EQ(i.kind(), ScenarioErrorKind::WrongType);
  EXPECT_NE(std::string(i.what()).find("formulation.paper.horizon must be an integer (got float 5)"),
            std::string::npos);

  EXPECT_EQ(parse_error("[formulation.landing]\nground_floor_enabled = 1\n").kind(), ScenarioErrorKind::WrongType);
  EXPECT_EQ(parse_error("name = 3\n").key(), "name");
  EXPECT_EQ(parse_error("vehicle = 3\n").kind(), ScenarioErrorKind::WrongType);
  const ScenarioError table = parse_error("[vehicle.mass]\nx = 1\n");
  EXPECT_EQ(table.kind(), ScenarioErrorKind::WrongType);
  EXPECT_EQ(table.key(), "vehicle.mass");
  const ScenarioError element = parse_error("[initial]\nstate = [1.0, 2.0, \"a\", 4.0, 5.0, 6.0]\n");
  EXPECT_EQ(element.kind(), ScenarioErrorKind::WrongType);
  EXPECT_NE(std::string(element.what()).find("initial.state[2] must be a number"), std::string::npos);
}

TEST(SimScenario, WrongArrayLength) {
  const ScenarioError e = parse_error("[initial]\nstate = [1.0, 2.0, 3.0]\n");
  EXPECT_EQ(e.kind(), ScenarioErrorKind::WrongLength);
  EXPECT_EQ(e.key(), "initial.state");
  EXPECT_EQ(std::string(e.what()), "scen.toml:2:9: initial.state must have 6 elements (got 3)");
  EXPECT_EQ(parse_error("[formulation.landing]\nR = [1.0]\n").kind(), ScenarioErrorKind::WrongLength);
  EXPECT_EQ(parse_error("[initial]\nstate = 3.0\n").kind(), ScenarioErrorKind::WrongType);
}

TEST(SimScenario, OutOfRangeNamesKeyAndValue) {
  const ScenarioError e = parse_error("[vehicle]\nmass = -3\n");
  EXPECT_EQ(e.kind(), ScenarioErrorKind::OutOfRange);
  EXPECT_EQ(e.key(), "vehicle.mass");
  EXPECT_EQ(std::string(e.what()), "scen.toml:2:8: vehicle.mass must be > 0 (got -3)");

  const ScenarioError thrust = parse_error("[vehicle]\nthrust_min = 100.0\nthrust_max = 50.0\n");
  EXPECT_EQ(thrust.key(), "vehicle.thrust_max");
  EXPECT_EQ(std::string(thrust.what()),
            "scen.toml:3:14: vehicle.thrust_max must be > vehicle.thrust_min (got 50 <= 100)");
  const ScenarioError floor = parse_error("[formulation.landing]\nthrust_floor = 600.0\n");
  EXPECT_EQ(floor.key(), "formulation.landing.thrust_floor");
  EXPECT_NE(std::string(floor.what()).find("formulation.landing.thrust_floor must be < vehicle.thrust_max (got 600 >= 600)"),
            std::string::npos)
      << floor.what();
  // Plant limits derived from the vehicle are checked too (no position: the key is not in the file).
  const ScenarioError plant = parse_error("[plant]\nthrust_min = 700.0\n");
  EXPECT_EQ(plant.key(), "plant.thrust_max");
  EXPECT_EQ(plant.line(), 0);

  EXPECT_NE(std::string(parse_error("[vehicle]\nnozzle_max = 1.6\n").what())
                .find("vehicle.nozzle_max must be in (0, pi/2) (got 1.6)"),
            std::string::npos);
  EXPECT_EQ(parse_error("[vehicle]\nnozzle_max = 0.0\n").kind(), ScenarioErrorKind::OutOfRange);
  EXPECT_EQ(parse_error("[touchdown]\nvx = -0.1\n").key(), "touchdown.vx");
  EXPECT_EQ(parse_error("[touchdown]\nx_err = 0.0\n").key(), "touchdown.x_err");
  EXPECT_EQ(parse_error("[formulation.landing]\nQ = [1.0, 1.0, -1.0, 1.0, 1.0, 1.0]\n").key(),
            "formulation.landing.Q[2]");
  const ScenarioError step = parse_error("[simulation]\nplant_step = 0.005\n");
  EXPECT_EQ(step.key(), "simulation.plant_step");
  EXPECT_NE(std::string(step.what()).find("must be in (0, 0.002]"), std::string::npos);
  EXPECT_EQ(parse_error("[disturbance]\nseed = -1\n").key(), "disturbance.seed");
  EXPECT_EQ(parse_error("[disturbance]\nnoise_std = [0.0, 0.0, -1.0, 0.0, 0.0, 0.0]\n").key(),
            "disturbance.noise_std[2]");
  EXPECT_EQ(parse_error("name = \"\"\n").key(), "name");
  // alpha_max = 0 is the generated "unset" value: allowed only while the bound is off.
  EXPECT_NO_THROW(parse_scenario("[formulation.landing]\nalpha_bound_enabled = false\nalpha_max = 0.0\n", "s.toml"));
  const ScenarioError alpha = parse_error("[formulation.landing]\nalpha_max = 0.0\n");
  EXPECT_EQ(alpha.key(), "formulation.landing.alpha_max");
  EXPECT_NE(std::string(alpha.what()).find("must be > 0 when formulation.landing.alpha_bound_enabled"),
            std::string::npos)
      << alpha.what();
}

TEST(SimScenario, PhysicallyImpossibleScenariosAreRejected) {
  // the body below the ground, judged by its lowest point (not by y): y = -50; y = -3 tilted by 0.5 rad
  const ScenarioError below = parse_error("[initial]\nstate = [100.0, -50.0, 0.0, 0.0, 0.0, 0.0]\n");
  EXPECT_EQ(below.key(), "initial.state");
  EXPECT_EQ(below.line(), 2);
  EXPECT_NE(std::string(below.what()).find("below the ground"), std::string::npos) << below.what();
  const ScenarioError tilted = parse_error("[initial]\nstate = [100.0, -3.0, 0.5, 0.0, 0.0, 0.0]\n");
  EXPECT_EQ(tilted.key(), "initial.state");
  // standing upright on the pad is possible (lowest point exactly 0), and so is y = -1 tilted by 1 rad (the
  // centre of mass is lower than upright, the lowest corner 1.3 m above the ground)
  EXPECT_NO_THROW(parse_scenario("[initial]\nstate = [400.0, 0.0, 0.0, 0.0, 0.0, 0.0]\n", "scen.toml"));
  EXPECT_NO_THROW(parse_scenario("[initial]\nstate = [400.0, -1.0, 1.0, 0.0, 0.0, 0.0]\n", "scen.toml"));
  // a vehicle that cannot lift itself: 80 kg, 600 N
  const ScenarioError heavy = parse_error("[vehicle]\nmass = 80.0\n");
  EXPECT_EQ(heavy.key(), "vehicle.thrust_max");
  EXPECT_NE(std::string(heavy.what()).find("cannot lift vehicle.mass"), std::string::npos) << heavy.what();
  // a heavy plant is a legitimate dispersion
  EXPECT_NO_THROW(parse_scenario("[plant]\nmass = 80.0\n", "scen.toml"));
  // a start the simulator would call diverged at once
  const ScenarioError far = parse_error("[initial]\nstate = [100.0, 600.0, 0.0, 2000.0, 0.0, 0.0]\n");
  EXPECT_NE(std::string(far.what()).find("simulation.max_speed"), std::string::npos) << far.what();
}

TEST(SimScenario, FuelBurnNeedsAnIspAndADryMassBelowTheWetMass) {
  const Scenario burn = parse_scenario("[plant]\nisp = 200.0\ndry_mass = 20.0\n", "scen.toml");
  EXPECT_EQ(burn.plant.isp, 200.0);
  EXPECT_EQ(burn.plant.dry_mass, 20.0);
  EXPECT_TRUE(burns_fuel(burn.plant));
  EXPECT_EQ(burn.plant.mass, burn.vehicle.mass);  // the vehicle keys still default to [vehicle]
  EXPECT_FALSE(burns_fuel(parse_scenario("", "scen.toml").plant));
  const ScenarioError no_dry = parse_error("[plant]\nisp = 200.0\n");
  EXPECT_EQ(no_dry.key(), "plant.dry_mass");
  EXPECT_NE(std::string(no_dry.what()).find("must be given (> 0) with plant.isp"), std::string::npos) << no_dry.what();
  const ScenarioError no_isp = parse_error("[plant]\ndry_mass = 20.0\n");
  EXPECT_EQ(no_isp.key(), "plant.isp");
  EXPECT_EQ(no_isp.line(), 0);  // a cross-key rule: reported at the key it names, which the file lacks
  const ScenarioError no_propellant = parse_error("[plant]\nisp = 200.0\ndry_mass = 30.0\n");
  EXPECT_EQ(no_propellant.key(), "plant.dry_mass");
  EXPECT_EQ(no_propellant.line(), 3);
  EXPECT_NE(std::string(no_propellant.what()).find("no propellant"), std::string::npos) << no_propellant.what();
  EXPECT_EQ(parse_error("[plant]\nisp = -1.0\ndry_mass = 20.0\n").key(), "plant.isp");
  EXPECT_THROW(parse_scenario("[vehicle]\nisp = 200.0\n", "scen.toml"), ScenarioError);  // not a vehicle key
}

TEST(SimScenario, NonFiniteValues) {
  const ScenarioError e = parse_error("[vehicle]\nmass = inf\n");
  EXPECT_EQ(e.kind(), ScenarioErrorKind::NonFinite);
  EXPECT_EQ(std::string(e.what()), "scen.toml:2:8: vehicle.mass must be finite (got inf)");
  const ScenarioError n = parse_error("[initial]\nstate = [0.0, 1.0, nan, 0.0, 0.0, 0.0]\n");
  EXPECT_EQ(n.kind(), ScenarioErrorKind::NonFinite);
  EXPECT_EQ(n.key(), "initial.state[2]");
  EXPECT_NE(std::string(n.what()).find("scen.toml:2:20: initial.state[2] must be finite (got nan)"), std::string::npos);
}

TEST(SimScenario, SyntaxErrorGivesLineAndColumn) {
  const ScenarioError e = parse_error("[vehicle]\nmass = 30.0\nlength = = 3\n");
  EXPECT_EQ(e.kind(), ScenarioErrorKind::Syntax);
  EXPECT_EQ(e.line(), 3);
  EXPECT_GT(e.column(), 0);
  const std::string prefix = "scen.toml:3:" + std::to_string(e.column()) + ": TOML syntax error";
  EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0U) << e.what();
  EXPECT_EQ(parse_error("[vehicle]\nmass = 1.0\nmass = 2.0\n").kind(), ScenarioErrorKind::Syntax);  // duplicate
}

TEST(SimScenario, CompileTimeSizesMustMatch) {
  const ScenarioError e = parse_error("[formulation.landing]\nhorizon = 50\n");
  EXPECT_EQ(e.kind(), ScenarioErrorKind::CompileTimeMismatch);
  EXPECT_EQ(e.key(), "formulation.landing.horizon");
  const std::string msg = e.what();
  EXPECT_NE(msg.find("scen.toml:2:11: formulation.landing.horizon must equal the compiled horizon"), std::string::npos)
      << msg;
  EXPECT_NE(msg.find("compile-time"), std::string::npos);
  EXPECT_NE(msg.find("regenerate"), std::string::npos);
  EXPECT_EQ(parse_error("[formulation.paper]\nsubsteps = 4\n").key(), "formulation.paper.substeps");
  EXPECT_EQ(parse_error("[formulation.paper]\nhorizon = 0\n").kind(), ScenarioErrorKind::OutOfRange);
}

TEST(SimScenario, MissingFileNamesIt) {
  try {
    load_scenario("/nonexistent/dir/scen.toml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.kind(), ScenarioErrorKind::Io);
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/dir/scen.toml: cannot open scenario file", 0), 0U) << e.what();
  }
}

TEST(SimScenario, MessagesAreOneLine) {
  for (const char* text :
       {"[vehicle]\nmas = 3\n", "[vehicle\n", "[vehicle]\nmass = -1\n", "[formulation.paper]\nhorizon = 7\n",
        // found by tests/fuzz/fuzz_scenario: toml++'s message for this syntax error has line breaks
        "naturbenois = n\n[0iitial]\n+state = [10]\n"}) {
    const ScenarioError e = parse_error(text);
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << text;
    EXPECT_EQ(e.detail().find('\n'), std::string::npos) << text;
  }
}

// Every key of the schema is documented in docs/cli.md as `section.key`.
TEST(SimScenario, EveryKeyIsDocumented) {
  std::ifstream in(kSource + "/docs/cli.md");
  ASSERT_TRUE(in) << "docs/cli.md missing";
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string doc = buf.str();
  EXPECT_NE(doc.find("`name`"), std::string::npos);
  Scenario probe = reference_scenario();
  visit_sections(probe, [&doc](const char* section, auto& cfg) {
    visit_fields(cfg, [&doc, section](const char* key, auto&, const Bounds&) {
      const std::string full = std::string("`") + section + "." + key + "`";
      EXPECT_NE(doc.find(full), std::string::npos) << full << " is not documented in docs/cli.md";
    });
  });
}

}  // namespace
}  // namespace rocket::sim
