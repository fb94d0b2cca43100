#include "scenarios/key_reference.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include "scenarios/loader.h"
#include "scenarios/yaml_reader.h"

namespace rocketsim::scenarios {

namespace {

// Scenarios (shipped ones, with overrides) that reach the loader's other branches.
const std::vector<std::pair<std::string, std::vector<std::string>>>& Variants() {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> v = {
      {"ascent_nominal",
       {"environment.earth.shape=sphere", "environment.wind={mode: constant, ned_m_s: [1, 2, 0]}",
        "environment.gravity.model=j2", "integrator.method=bdf", "integrator.max_step_s=0.5",
        "integrator.max_order=3"}},
      {"ascent_nominal",
       {"environment.wind={mode: table, alt_m: [0, 1000], north_m_s: [0, 5], east_m_s: [0, 1], "
        "down_m_s: [0, 0]}"}},
      {"ascent_nominal", {"environment.wind={mode: none}", "output.files=[trajectory, events]"}},
      {"ascent_nominal",
       {"guidance.phases=[{type: vertical, end_s: 8}, {type: pitch_rate, pitch_rate_deg_s: -1, "
        "end_s: 10}, "
        "{type: kick, angle_deg: 3, end_s: 15}, {type: gravity_turn, end_s: 100, "
        "blend_time_constant_s: 4}, "
        "{type: table, end_s: 400, time_s: [100, 400], pitch_deg: [40, 10], yaw_deg: [0, 0], "
        "roll_deg: [0, 0]}]"}},
      {"paper_accel_step",
       {"imu.faults=[{channel: gyro, sensor: 2, type: ramp, onset_s: 10, end_s: 20, "
        "rate_deg_h_per_s: 1}, "
        "{channel: accel, sensor: 3, type: stuck, onset_s: 11}, {channel: accel, sensor: 4, type: "
        "noise, onset_s: 12, factor: 3}, "
        "{channel: gyro, sensor: 5, type: scale_factor, onset_s: 13, delta_ppm: 100}, "
        "{channel: gyro, sensor: 6, type: zero, onset_s: 14}, {channel: gyro, sensor: 1, type: "
        "step, onset_s: 15, bias_deg_h: 10}, "
        "{channel: accel, sensor: 1, type: step, onset_s: 16, bias_mg: 1}, {channel: accel, "
        "sensor: 2, type: ramp, onset_s: 17, rate_mg_per_s: 1}]",
        "fdi.accel.threshold=40", "fdi.accel.pfa=null",
        "fdi.gyro.absorption_guard={enabled: true, threshold: 50}",
        "fdi.gyro.persistence={m: 2, n: 3}"}},
      {"paper_accel_step",
       {"fdi.accel.exclude=[2]", "imu.gyro.model=ideal", "imu.gyro.noise_1sigma_deg_h=0.01",
        "imu.accel.model=ideal", "imu.accel.vrw_m_s_sqrt_h=0.01",
        "fdi.gyro.absorption_guard={enabled: true, pfa: 0.001}"}},
      {"orbit_insertion",
       {"guidance.orbit.inclination_deg=20", "guidance.orbit.perigee_alt_km=null",
        "guidance.orbit.apogee_alt_km=null", "guidance.orbit.semi_major_axis_km=6728",
        "guidance.orbit.eccentricity=0.01"}},
  };
  return v;
}

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|')
      out += "\\|";
    else
      out += c;
  }
  return out;
}

}  // namespace

std::string UnitOfKey(const std::string& key) {
  // Longest suffix first.
  static const std::vector<std::pair<std::string, std::string>> kUnits = {
      {"_deg_h_per_s", "deg/h/s"},
      {"_mg_per_s", "mg/s"},
      {"_kg_m2", "kg m^2"},
      {"_m3_s2", "m^3/s^2"},
      {"_km", "km"},
      {"_rad_s", "rad/s"},
      {"_deg_s", "deg/s"},
      {"_deg_h", "deg/h"},
      {"_m_s2", "m/s^2"},
      {"_kg_s", "kg/s"},
      {"_m_s", "m/s"},
      {"_per_rad", "1/rad"},
      {"_ppm", "ppm"},
      {"_deg", "deg"},
      {"_rad", "rad"},
      {"_hz", "Hz"},
      {"_kg", "kg"},
      {"_m2", "m^2"},
      {"_Pa", "Pa"},
      {"_mg", "mg"},
      {"_ug", "ug"},
      {"_N", "N"},
      {"_Nm", "N m"},
      {"_m", "m"},
      {"_s", "s"},
      {"_g", "g (9.80665 m/s^2)"}};
  // The leaf's suffix, else its section's (inertia_kg_m2.xx, euler_deg.yaw).
  std::string rest = key;
  for (int level = 0; level < 2 && !rest.empty(); ++level) {
    const auto dot = rest.rfind('.');
    std::string leaf = rest.substr(dot == std::string::npos ? 0 : dot + 1);
    if (const auto b = leaf.find('['); b != std::string::npos) leaf.resize(b);
    for (const auto& [suffix, unit] : kUnits) {
      if (leaf.size() > suffix.size() &&
          leaf.compare(leaf.size() - suffix.size(), suffix.size(), suffix) == 0)
        return unit;
    }
    if (dot == std::string::npos) break;
    rest = rest.substr(0, dot);
  }
  return "";
}

std::string ScenarioKeyReference() {
  KeyRecorder rec;
  for (const auto& name : EmbeddedScenarioNames()) LoadScenarioFile(name);
  for (const auto& [name, sets] : Variants()) LoadScenarioFile(name, sets);
  // Group by top-level section, in the order the loader reads them.
  std::vector<std::string> order;
  std::map<std::string, std::vector<const KeyRecord*>> groups;
  for (const auto& r : rec.records()) {
    const std::string top = r.path.substr(0, r.path.find_first_of(".["));
    const bool leaf_is_top = top == r.path;
    const std::string group =
        leaf_is_top && r.type != "section" && r.type != "list" ? "(top level)" : top;
    if (groups.find(group) == groups.end()) order.push_back(group);
    groups[group].push_back(&r);
  }
  std::ostringstream md;
  md << "# Scenario key reference\n\n"
        "Every key a scenario file can hold, as the loader reads it: generated by `rocketsim "
        "reference`\n"
        "from the loader itself (every shipped scenario and variants that take its other branches "
        "are\n"
        "loaded and each key read is recorded), and checked against this page by the tests, so it\n"
        "cannot drift from what the program accepts. `[i]` stands for a list index. Keys without "
        "a\n"
        "default are required when their section is present; a section's own line says whether "
        "the\n"
        "section may be left out. Keys that apply only to some choices (a phase `type`, a fault\n"
        "`type`, a wind `mode`) are listed together; the loader names the ones a choice accepts "
        "when\n"
        "an unknown key is given. Units follow from the key's suffix; `null` as a value removes a "
        "key\n"
        "(for instance one inherited from `base:`). The meaning of each key is in\n"
        "[getting_started.md](getting_started.md), [method.md](method.md),\n"
        "[vehicle_data.md](vehicle_data.md) and [glossary.md](glossary.md).\n";
  for (auto& [name, rows] : groups) {
    std::stable_sort(rows.begin(), rows.end(),
                     [](const KeyRecord* a, const KeyRecord* b) { return a->path < b->path; });
  }
  for (const auto& g : order) {
    md << "\n## " << (g == "(top level)" ? "Top level" : "`" + g + "`") << "\n\n"
       << "| key | type | unit | default | rule |\n|---|---|---|---|---|\n";
    for (const KeyRecord* r : groups[g]) {
      const bool section = r->type == "section" || r->type == "list";
      const std::string def = !r->optional                        ? "required"
                              : section || r->fallback.empty()    ? "optional"
                              : r->fallback == KeyRecord::kVaries ? "derived (from other keys)"
                                                                  : r->fallback;
      md << "| `" << Escape(r->path) << "` | " << Escape(r->type) << " | "
         << (section ? "" : UnitOfKey(r->path)) << " | " << Escape(def) << " | "
         << Escape(r->rule == "must be a finite number" ? "" : r->rule) << " |\n";
    }
  }
  return md.str();
}

}  // namespace rocketsim::scenarios
