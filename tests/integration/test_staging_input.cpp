// The staging sequence is checked before flight: an upper stage timed to ignite while the
// stage below still burns is an input error (exit 2 in the CLI), not a runtime failure.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "dynamics/vehicle.h"
#include "input/yaml_reader.h"
#include "scenarios/loader.h"

namespace {

using rocketsim::input::InputError;
using rocketsim::scenarios::LoadScenarioFile;

TEST(StagingInput, OverlappingIgnitionIsRejectedWithTheBurnoutTime) {
  // Stage 1 of ascent_nominal burns 110 t at 2.2 MN / (300 s * g0): 147.09975 s.
  const double burn = 110000.0 / (2.2e6 / (300.0 * rocketsim::dynamics::kG0));
  try {
    LoadScenarioFile("ascent_nominal", {"vehicle.stages[1].engine.ignition={time_s: 100}"});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "vehicle.stages[1].engine");
    EXPECT_NE(e.rule().find("one engine burns at a time"), std::string::npos) << e.rule();
    EXPECT_NE(e.rule().find(std::to_string(burn).substr(0, 7)), std::string::npos) << e.rule();
    EXPECT_GT(e.line(), 0);
  }
}

TEST(StagingInput, IgnitionAfterBurnoutIsAccepted) {
  EXPECT_NO_THROW(
      LoadScenarioFile("ascent_nominal", {"vehicle.stages[1].engine.ignition={time_s: 148}"}));
  // The shipped sequence (ignition 1 s after a separation 1 s after burnout) is valid too.
  EXPECT_NO_THROW(LoadScenarioFile("ascent_nominal"));
}

// Boosters (ascent_boosters: group, core, upper stage) burn with the core; any other
// overlap is still an input error, reported at the key that breaks the rule.
// in_file: the key broken is one of the file's (reported with its line); otherwise the value
// came from the --set override, which the error names (no line).
void ExpectRejected(const std::vector<std::string>& overrides, const std::string& key,
                    const std::string& rule_part, bool in_file = false) {
  try {
    LoadScenarioFile("ascent_boosters", overrides);
    ADD_FAILURE() << "accepted: " << overrides.front();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), key) << overrides.front();
    EXPECT_NE(e.rule().find(rule_part), std::string::npos) << e.rule();
    if (in_file) {
      EXPECT_NE(e.file().find("ascent_boosters.yaml"), std::string::npos) << e.file();
      EXPECT_GT(e.line(), 0) << overrides.front();
    } else {
      EXPECT_EQ(e.file(), "--set") << e.what();
      EXPECT_EQ(e.line(), 0) << e.what();
    }
  }
}

TEST(StagingInput, BoostersBurnInParallelWithTheCore) {
  const auto s = LoadScenarioFile("ascent_boosters");
  ASSERT_EQ(s.truth.vehicle.stages.size(), 3u);
  ASSERT_TRUE(s.truth.vehicle.stages[0].boosters.has_value());
  EXPECT_EQ(s.truth.vehicle.stages[0].boosters->count(), 2);
  // Boosters lit after the core (air start at 10 s) are accepted too.
  EXPECT_NO_THROW(
      LoadScenarioFile("ascent_boosters", {"vehicle.stages[0].engine.ignition={time_s: 10}"}));
}

TEST(StagingInput, OnlyBoosterGroupsBurnInParallel) {
  // The upper stage lit while the core burns (core burnout 147.1 s).
  ExpectRejected({"vehicle.stages[2].engine.ignition={time_s: 100}"}, "vehicle.stages[2].engine",
                 "only booster groups burn in parallel", true);
  // Boosters lit when the upper stage burns: there is a core (not a group) between them.
  ExpectRejected({"vehicle.stages[0].engine.ignition={time_s: 200}"},
                 "vehicle.stages[1].separation", "stages separate from the bottom up", true);
  ExpectRejected({"vehicle.stages[0].separation={time_s: 200}"}, "vehicle.stages[1].separation",
                 "below it stays attached until 200", true);
}

TEST(StagingInput, BoosterGroupRules) {
  ExpectRejected({"vehicle.stages[0].boosters={count: 2, roll_positions_deg: [0, 180]}"},
                 "vehicle.stages[0].boosters", "exactly one of count and roll_positions_deg");
  ExpectRejected({"vehicle.stages[0].boosters.roll_positions_deg=[10, 180]"},
                 "vehicle.stages[0].boosters.roll_positions_deg[0]", "must be 0");
  ExpectRejected({"vehicle.stages[0].boosters.roll_positions_deg=[0, 90, 90]"},
                 "vehicle.stages[0].boosters.roll_positions_deg[2]", "strictly increasing");
  ExpectRejected({"vehicle.stages[0].boosters={count: 7}"}, "vehicle.stages[0].boosters.count",
                 "[2, 6]");
  ExpectRejected({"vehicle.stages[0].boosters={count: 2.5}"}, "vehicle.stages[0].boosters.count",
                 "whole number");
  ExpectRejected({"vehicle.stages[0].aero={reference_area_m2: 1}"}, "vehicle.stages[0].aero",
                 "no configuration of its own");
  ExpectRejected({"vehicle.stages[1].aero_increment={reference_area_m2: 1}"},
                 "vehicle.stages[1].aero_increment", "only a booster group");
  ExpectRejected({"vehicle.stages[0].boosters.cant_deg=45"}, "vehicle.stages[0].boosters.cant_deg",
                 "30");
}

}  // namespace
