// The per-sample columns of fdi_<channel>.csv for studies that score every sample
// (fault_active, trusted_mask_start, argmax_fi, argmax_fi_star), and channels that start with
// sensors excluded (fdi.<channel>.exclude), checked on the in-memory tables of real runs.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "flight/runner.h"
#include "input/yaml_reader.h"
#include "scenarios/loader.h"

namespace {

using rocketsim::output::ColumnTable;
using rocketsim::scenarios::LoadScenarioFile;

std::size_t Col(const ColumnTable& t, const std::string& name) {
  for (std::size_t i = 0; i < t.columns(); ++i) {
    if (t.names()[i] == name) return i;
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

rocketsim::flight::RunTables Fly(const std::vector<std::string>& sets) {
  const auto s = LoadScenarioFile("paper_accel_step", sets);
  rocketsim::flight::RunTables t;
  rocketsim::flight::RunOptions opt;
  opt.write_files = false;
  opt.tables = &t;
  const auto r = rocketsim::flight::RunScenario(s, opt);
  EXPECT_TRUE(r.ok) << r.reason;
  return t;
}

TEST(FdiColumns, FaultActiveTrustedAtStartAndArgmaxPerSample) {
  const auto t = Fly({"duration_s=33"});
  const ColumnTable& a = *t.fdi_accel;
  const auto& ts = a.column(Col(a, "t_s"));
  const auto& active = a.column(Col(a, "fault_active"));
  const auto& start = a.column(Col(a, "trusted_mask_start"));
  const auto& after = a.column(Col(a, "trusted_mask"));
  const auto& am = a.column(Col(a, "argmax_fi"));
  const auto& ams = a.column(Col(a, "argmax_fi_star"));
  bool saw_onset = false;
  for (std::size_t k = 0; k < a.rows(); ++k) {
    // The 0.5 mg step on accelerometer 1 acts from 30 s on (bit 0); nothing acts before.
    EXPECT_EQ(active[k], ts[k] >= 30.0 - 1e-9 ? 1.0 : 0.0) << ts[k];
    // The start-of-tick set is the previous row's set after its decision.
    if (k > 0) EXPECT_EQ(start[k], after[k - 1]) << ts[k];
    // argmax recomputed from the fi columns.
    for (const auto& [col, prefix] : {std::pair{&am, "fi_"}, std::pair{&ams, "fi_star_"}}) {
      int best = 0;
      double v_best = -1.0;
      for (int j = 1; j <= 6; ++j) {
        const double v = a.column(Col(a, prefix + std::to_string(j)))[k];
        if (std::isfinite(v) && v > v_best) v_best = v, best = j;
      }
      EXPECT_EQ((*col)[k], best) << prefix << " at " << ts[k];
    }
    if (std::abs(ts[k] - 30.0) < 1e-9) {
      saw_onset = true;
      EXPECT_EQ(start[k], 63.0);  // all six at the start of the onset tick ...
      EXPECT_EQ(after[k], 62.0);  // ... sensor 1 isolated by its end
      EXPECT_EQ(ams[k], 1.0);
    }
  }
  EXPECT_TRUE(saw_onset);
}

TEST(FdiColumns, ExcludedSensorsAreOutFromTheStart) {
  const auto t = Fly({"duration_s=33", "fdi.accel.exclude=[4, 6]"});
  const ColumnTable& a = *t.fdi_accel;
  const double without_4_6 = 63 - 8 - 32;
  EXPECT_EQ(a.column(Col(a, "trusted_mask_start"))[0], without_4_6);
  EXPECT_EQ(a.column(Col(a, "n_trusted"))[0], 4.0);
  EXPECT_TRUE(std::isnan(a.column(Col(a, "fi_4"))[0]));
  // With 4 sensors the channel detects the step and cannot isolate it (detect_only).
  const auto& ts = a.column(Col(a, "t_s"));
  const auto& alarm = a.column(Col(a, "alarm"));
  const auto& iso = a.column(Col(a, "isolated_sensor"));
  double first_alarm = -1.0, isolations = 0.0;
  for (std::size_t k = 0; k < a.rows(); ++k) {
    if (alarm[k] > 0 && first_alarm < 0) first_alarm = ts[k];
    isolations += iso[k] > 0;
  }
  EXPECT_NEAR(first_alarm, 30.0, 1e-9);
  EXPECT_EQ(isolations, 0.0);
  // The gyro channel is untouched.
  EXPECT_EQ(t.fdi_gyro->column(Col(*t.fdi_gyro, "n_trusted"))[0], 6.0);
}

TEST(FdiColumns, ExcludeRules) {
  const auto err = [](const std::string& set) {
    try {
      LoadScenarioFile("paper_accel_step", {set});
    } catch (const rocketsim::input::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(err("fdi.accel.exclude=[7]").find("must be in [1, 6]"), std::string::npos);
  EXPECT_NE(err("fdi.accel.exclude=[2, 2]").find("lists sensor 2 twice"), std::string::npos);
  EXPECT_NE(err("fdi.accel.exclude=[1, 2, 3, 4]").find("must leave at least 3 of the 6 sensors"),
            std::string::npos);
  EXPECT_NE(err("fdi.accel.exclude=[1.5]").find("integers"), std::string::npos);
  EXPECT_EQ(err("fdi.gyro.exclude=[1, 2, 3]"), "accepted");
}

}  // namespace
