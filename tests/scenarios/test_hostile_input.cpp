// Input built to break the loader rather than to describe a flight: self-referential
// aliases, alias fan-out, list indices beyond any integer type, keys that are not names.
// Each must end in an InputError (exit 2) naming file, line and key, quickly.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "reject_support.h"

namespace rocketsim::scenarios {
using namespace rocketsim::input;
using namespace rocketsim::flight;
namespace {

constexpr const char* kFile = "hostile.yaml";

// Nine levels of ten aliases each: 10^9 values once expanded, 600 bytes of text.
std::string AliasFanOut() {
  std::string t = "name: x\na0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 10; ++i) {
    t += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int j = 0; j < 10; ++j) t += (j ? ", *a" : "*a") + std::to_string(i - 1);
    t += "]\n";
  }
  return t;
}

TEST(HostileInput, SelfReferentialAliasInAFile) {
  const InputError e = test::RejectScenario("name: x\nloop: &a [*a]\n", kFile);
  EXPECT_EQ(e.file(), kFile);
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key().rfind("loop[0][0]", 0), 0u) << e.key();
  EXPECT_NE(e.rule().find("nested deeper than 64 levels"), std::string::npos) << e.rule();
}

TEST(HostileInput, SelfReferentialAliasInASetValue) {
  const InputError e = test::RejectScenario("name: x\n", kFile, {"x=&a [*a]"});
  EXPECT_EQ(e.file(), "--set");
  EXPECT_EQ(e.line(), 0);
  EXPECT_NE(e.rule().find("self-referential alias"), std::string::npos) << e.rule();
}

TEST(HostileInput, AliasFanOutIsRefusedQuickly) {
  const auto t0 = std::chrono::steady_clock::now();
  const InputError e = test::RejectScenario(AliasFanOut(), kFile);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NE(e.rule().find("more than 500000 values once aliases are expanded"), std::string::npos)
      << e.rule();
  EXPECT_LT(s, 10.0);  // a budget of 500,000 values, not 10^9 (about 0.1 s in Release)
  const InputError set = test::RejectScenario("name: x\n", kFile, {"x=" + AliasFanOut().substr(8)});
  EXPECT_EQ(set.file(), "--set");
}

TEST(HostileInput, ListIndexBeyondAnyInteger) {
  const InputError e = test::RejectScenario("name: x\n", kFile, {"a[99999999999999999999]=1"});
  EXPECT_EQ(e.file(), "--set");
  EXPECT_EQ(e.key(), "a[99999999999999999999]");
  EXPECT_NE(e.rule().find("must be below 1000000000"), std::string::npos) << e.rule();
}

TEST(HostileInput, MapKeyThatIsAList) {
  const InputError e = test::RejectScenario("name: x\n? [a, b]\n: 1\n", kFile);
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(e.rule().find("a map key must be a plain name"), std::string::npos) << e.rule();
}

// A maximum step that makes a flight crawl (0.2 us steps flew 0.5 s in 11 s).
TEST(HostileInput, MaximumStepBelowAMicrosecond) {
  const InputError e =
      test::RejectScenario("base: nesc_01\nname: x\n", kFile, {"integrator.max_step_s=2e-7"});
  EXPECT_EQ(e.key(), "integrator.max_step_s");
  EXPECT_NE(e.rule().find("must be 0 (no limit) or >= 1e-06"), std::string::npos) << e.rule();
}

// In a file with base:, an error on a key of the file itself names the file's own line (it
// was reported at line 1 or without a line); keys inherited from the base have none.
TEST(HostileInput, ErrorsInAFileWithBaseCarryTheirLine) {
  const InputError e = test::RejectScenario(
      "base: nesc_01\nname: mine\n\n\n\n\n\n\n\nintegrator: {rel_tol: 5}\n", kFile);
  EXPECT_EQ(e.file(), kFile);
  EXPECT_EQ(e.line(), 10);
  EXPECT_EQ(e.key(), "integrator.rel_tol");
  const InputError nested = test::RejectScenario(
      "base: paper_no_fault\nname: mine\nimu:\n  gyro:\n    noise_1sigma_deg_h: -3\n", kFile);
  EXPECT_EQ(nested.line(), 5);
  EXPECT_EQ(nested.key(), "imu.gyro.noise_1sigma_deg_h");
}

// A gyro noise of 1e-12 deg/h passed check and failed the run at 0.05 s (the compensation
// filter's covariance is not positive in double precision): check refuses it now.
TEST(HostileInput, SensorNoiseBelowWhatTheCompensationFilterResolves) {
  const InputError e = test::RejectScenario("base: paper_no_fault\nname: x\n", kFile,
                                            {"imu.gyro.noise_1sigma_deg_h=1e-12"});
  EXPECT_EQ(e.key(), "fdi.gyro");
  EXPECT_NE(e.rule().find("at least 1e-06 deg/h"), std::string::npos) << e.rule();
  EXPECT_NE(e.rule().find("imu.gyro.noise_1sigma_deg_h"), std::string::npos) << e.rule();
}

// Physically meaningless values that once flew to exit 0.
TEST(HostileInput, PhysicallyMeaninglessVehicleAndInitialValues) {
  struct Case {
    std::string set, key, rule;
  };
  const std::vector<Case> cases = {
      {"vehicle.stages[0].engine.thrust_vac_N=1e15", "vehicle.stages[0].engine.thrust_vac_N",
       "(0, 1000000000]"},
      // Within the thrust range, but 2,000 g on this 150 t vehicle.
      {"vehicle.stages[0].engine.thrust_vac_N=3e9", "vehicle.stages[0].engine.thrust_vac_N",
       "(0, 1000000000]"},
      {"vehicle.stages[0].engine.thrust_vac_N=9e8", "vehicle.stages[0].engine", "more than 100 g"},
      {"vehicle.stages[0].dry.cg_m=[1e12, 0, 0]", "vehicle.stages[0].dry.cg_m",
       "within [-1000, 1000] m"},
      {"vehicle.stages[1].aero.CA=-1000", "vehicle.stages[1].aero.CA", "within [-100, 100]"},
      {"initial.body_rates_deg_s=[1e6, 0, 0]", "initial.body_rates_deg_s", "one turn per second"},
      {"environment.earth={shape: sphere, radius_m: 1}", "environment.earth.radius_m",
       "[100000, 100000000]"},
  };
  for (const auto& c : cases) {
    const InputError e = test::RejectScenario("base: ascent_nominal\nname: x\n", kFile, {c.set});
    EXPECT_EQ(e.key(), c.key) << c.set;
    EXPECT_NE(e.rule().find(c.rule), std::string::npos) << c.set << ": " << e.rule();
  }
}

TEST(HostileInput, NameThatIsNotUtf8) {
  const InputError e = test::RejectScenario("name: x\n", kFile, {"name=\xfe"});
  EXPECT_EQ(e.key(), "name");
  EXPECT_NE(e.rule().find("must be UTF-8 text"), std::string::npos) << e.rule();
}

TEST(HostileInput, NameThatLeavesTheRunsDirectory) {
  for (const char* name : {"../..", "a/b", "..", "a\\b"}) {
    const InputError e = test::RejectScenario("name: x\n", kFile, {std::string("name=") + name});
    EXPECT_EQ(e.key(), "name") << name;
    EXPECT_NE(e.rule().find("output directory"), std::string::npos) << name << ": " << e.rule();
  }
}

TEST(HostileInput, Utf8Validation) {
  EXPECT_TRUE(IsValidUtf8("plain ascii"));
  EXPECT_TRUE(IsValidUtf8("\xc3\xa9t\xc3\xa9 \xe2\x82\xac \xf0\x9f\x9a\x80"));  // été € rocket
  EXPECT_FALSE(IsValidUtf8("\xfe"));
  EXPECT_FALSE(IsValidUtf8("\xc3"));              // truncated
  EXPECT_FALSE(IsValidUtf8("\xc0\xaf"));          // overlong '/'
  EXPECT_FALSE(IsValidUtf8("\xed\xa0\x80"));      // UTF-16 surrogate
  EXPECT_FALSE(IsValidUtf8("\xf4\x90\x80\x80"));  // beyond U+10FFFF
}

}  // namespace
}  // namespace rocketsim::scenarios
