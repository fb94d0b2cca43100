#include "scenarios/campaign.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "montecarlo/stats.h"
#include "scenarios/campaign_mission.h"
#include "scenarios/campaign_windows.h"
#include "scenarios/closed_loop.h"
#include "scenarios/orbit_report.h"
#include "scenarios/yaml_reader.h"
#include "sensors/random.h"

namespace rocketsim::scenarios {

namespace {

using nlohmann::json;

std::vector<std::string> Strings(const Node& parent, const std::string& key,
                                 const std::vector<std::string>& allowed) {
  const Node n = parent.Child(key);
  if (!n.IsSequence() || n.size() == 0) n.Fail("must be a non-empty list");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const Node e = n.Element(i);
    if (!e.IsScalar()) e.Fail("must be a string");
    const std::string v = e.raw().Scalar();
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
      std::string a;
      for (const auto& x : allowed) a += (a.empty() ? "" : ", ") + x;
      e.Fail("must be one of " + a + ", found '" + v + "'");
    }
    out.push_back(v);
  }
  return out;
}

UniformRange ReadRange(const Node& n, const std::string& key, Range r) {
  const std::vector<double> v = n.Numbers(key, 2, false, r);
  if (v.size() != 2 || v[1] < v[0]) n.Child(key).Fail("must be [low, high] with low <= high");
  return {v[0], v[1]};
}

std::string Emit(const YAML::Node& n) {
  YAML::Emitter e;
  e.SetMapFormat(YAML::Flow);
  e.SetSeqFormat(YAML::Flow);
  e << n;
  return e.c_str();
}

// A configuration's overrides: its keys apply to both channels' fdi sections, those under
// `gyro:` / `accel:` to one.
std::vector<std::string> ConfigOverrides(const Node& n) {
  std::vector<std::string> out;
  for (const auto& kv : n.raw()) {
    const std::string key = kv.first.as<std::string>();
    if (key == "name") continue;
    if (key == "gyro" || key == "accel") {
      if (!kv.second.IsMap()) n.Child(key).Fail("must be a map of FDI channel keys");
      for (const auto& c : kv.second) {
        out.push_back("fdi." + key + "." + c.first.as<std::string>() + "=" + Emit(c.second));
      }
      continue;
    }
    for (const char* ch : {"gyro", "accel"}) out.push_back(std::string("fdi.") + ch + "." + key + "=" + Emit(kv.second));
  }
  return out;
}

std::string Number(double v) { return CsvNumber(v); }

std::string ResolveScenario(const std::string& campaign_file, const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(campaign_file).parent_path() / name;
  if (std::filesystem::is_regular_file(p)) return p.string();
  return name;
}

}  // namespace

Campaign LoadCampaign(const std::string& path, long runs, const std::vector<std::string>& extra_set) {
  std::string text;
  std::string file = path;
  if (std::filesystem::is_regular_file(path)) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  } else {
    // A shipped campaign by name (scenarios/campaigns/<name>.yaml, embedded).
    // (`rocketsim list` names them campaigns/<name>.)
    std::string name = path.rfind("campaigns/", 0) == 0 ? path.substr(10) : path;
    if (name.size() > 5 && name.substr(name.size() - 5) == ".yaml") name.resize(name.size() - 5);
    text = EmbeddedScenarioText("campaigns/" + name);
    if (text.empty() || name.find('/') != std::string::npos) {
      throw InputError(path, 0, "", "no such campaign file, and no shipped campaign of that name (shipped: " + Join(EmbeddedCampaignNames()) + ")");
    }
    file = "embedded:campaigns/" + name + ".yaml";
  }
  return ParseCampaign(text, file, runs, extra_set);
}

bool IsCampaign(const std::string& path_or_name) {
  if (std::filesystem::is_regular_file(path_or_name)) {
    try {
      const YAML::Node doc = YAML::LoadFile(path_or_name);
      return doc.IsMap() && doc["configurations"];
    } catch (const YAML::Exception&) {
      return false;  // the scenario loader reports the syntax error
    }
  }
  std::string name = path_or_name;
  if (name.rfind("campaigns/", 0) == 0) name = name.substr(10);
  if (name.size() > 5 && name.substr(name.size() - 5) == ".yaml") name.resize(name.size() - 5);
  if (name.find('/') != std::string::npos) return false;
  return !EmbeddedScenarioText("campaigns/" + name).empty() && EmbeddedScenarioText(name).empty();
}

Campaign ParseCampaign(const std::string& text, const std::string& file, long runs,
                       const std::vector<std::string>& extra_set) {
  const Node root = Node::Parse(text, file);
  Campaign c;
  c.document = YamlToJson(root.raw());
  c.file = file;
  c.name = root.String("name");
  if (const std::string rule = NameRule(c.name); !rule.empty()) root.Child("name").Fail(rule);
  c.description = root.StringOr("description", "");
  c.scenario = root.String("scenario");
  if (root.Has("set")) c.scenario_set = Strings(root, "set", {});
  // At most a million flights (at 10 flights/s, 28 hours on this machine's two cores; the
  // list of runs to do is made before the first one flies).
  constexpr long kMaxRuns = 1000000;
  c.runs = root.Integer("runs", Range::Closed(1, kMaxRuns));
  if (runs > kMaxRuns) throw InputError("--runs", 0, "runs", "must be in [1, 1000000], found " + std::to_string(runs));
  if (runs > 0) c.runs = runs;
  c.seed = static_cast<std::uint64_t>(root.IntegerOr("seed", 1, Range::Closed(0, 2e9)));

  if (auto f = root.OptionalChild("faults")) {
    CampaignFaults& cf = c.faults;
    cf.probability = f->NumberOr("probability", 0.5, Range::Closed(0.0, 1.0));
    for (const auto& s : Strings(*f, "channels", {"gyro", "accel"})) {
      cf.channels.push_back(s == "gyro" ? sensors::SensorKind::Gyro : sensors::SensorKind::Accel);
    }
    const std::vector<double> sn = f->Numbers("sensors", 2, false, Range::Closed(1, 12));
    if (sn.size() != 2 || sn[1] < sn[0] || sn[0] != std::floor(sn[0]) || sn[1] != std::floor(sn[1])) {
      f->Child("sensors").Fail("must be [first, last], whole sensor numbers, first <= last");
    }
    cf.sensor_lo = static_cast<int>(sn[0]);
    cf.sensor_hi = static_cast<int>(sn[1]);
    for (const auto& s : Strings(*f, "types", {"step", "ramp", "stuck"})) {
      cf.types.push_back(s == "step"   ? sensors::FaultType::Step
                         : s == "ramp" ? sensors::FaultType::Ramp
                                       : sensors::FaultType::Stuck);
    }
    cf.onset_s = ReadRange(*f, "onset_s", Range::Closed(0.0, 1e6));
    const bool g = std::count(cf.channels.begin(), cf.channels.end(), sensors::SensorKind::Gyro) > 0;
    const bool a = std::count(cf.channels.begin(), cf.channels.end(), sensors::SensorKind::Accel) > 0;
    auto sizes = [&](const char* type, const char* gkey, const char* akey, UniformRange* gr, UniformRange* ar) {
      const bool used = std::count(cf.types.begin(), cf.types.end(),
                                   std::string(type) == "step" ? sensors::FaultType::Step
                                                               : sensors::FaultType::Ramp) > 0;
      if (!used) return;
      const Node s = f->Child(type);
      // Fault sizes up to 1e6 deg/h (280 deg/s) and 1e6 mg (1,000 g), or per second for ramps.
      if (g) *gr = ReadRange(s, gkey, Range::Closed(0.0, 1e6));
      if (a) *ar = ReadRange(s, akey, Range::Closed(0.0, 1e6));
      s.Finish();
    };
    sizes("step", "gyro_deg_h", "accel_mg", &cf.step_gyro_deg_h, &cf.step_accel_mg);
    sizes("ramp", "gyro_deg_h_per_s", "accel_mg_per_s", &cf.ramp_gyro_deg_h_per_s, &cf.ramp_accel_mg_per_s);
    f->Finish();
  }
  if (auto d = root.OptionalChild("dispersions")) {
    dynamics::Dispersions& s = c.dispersion_sigma;
    const Range r = Range::Closed(0.0, 0.5);
    s.thrust_scale = d->NumberOr("thrust_scale", 0.0, r);
    s.isp_scale = d->NumberOr("isp_scale", 0.0, r);
    s.dry_mass_scale = d->NumberOr("dry_mass_scale", 0.0, r);
    s.cg_offset_m = d->Vector3Or("cg_offset_m", Eigen::Vector3d::Zero(), Range::Closed(0.0, 1.0));
    s.aero_axial_scale = d->NumberOr("aero_axial_scale", 0.0, r);
    s.aero_normal_scale = d->NumberOr("aero_normal_scale", 0.0, r);
    s.aero_moment_scale = d->NumberOr("aero_moment_scale", 0.0, r);
    d->Finish();
  }

  if (auto sw = root.OptionalChild("sweep")) {
    c.sweep.name = sw->String("name");
    c.sweep.keys = Strings(*sw, "keys", {});
    c.sweep.base = sw->Numbers("base", 1);
    c.sweep.values = sw->Numbers("values", 1, true, Range::Positive());
    if (c.sweep.base.size() != c.sweep.keys.size()) sw->Child("base").Fail("needs one base value per key");
    sw->Finish();
  }
  c.sample_windows = ReadSampleWindows(root);
  c.mission = ReadMission(root);
  const std::string fly = root.String("fly");
  c.fly_each = fly == "each";

  const Node cfgs = root.Child("configurations");
  if (!cfgs.IsSequence() || cfgs.size() == 0) cfgs.Fail("must be a non-empty list of FDI configurations");
  std::vector<std::string> base_set = c.scenario_set;
  base_set.push_back("output.kml=false");
  base_set.insert(base_set.end(), extra_set.begin(), extra_set.end());
  const std::string scenario_path = ResolveScenario(file, c.scenario);
  for (std::size_t i = 0; i < cfgs.size(); ++i) {
    const Node n = cfgs.Element(i);
    if (!n.IsMap()) n.Fail("must be a map with a name and FDI channel keys");
    CampaignConfig cc;
    cc.name = n.String("name");
    if (cc.name.empty() || cc.name.find_first_of(",\"\n ") != std::string::npos) {
      n.Child("name").Fail("must be a non-empty name without spaces, commas or quotes");
    }
    for (const auto& o : c.configs) {
      if (o.name == cc.name) n.Child("name").Fail("configuration names must be unique: '" + cc.name + "' repeats");
    }
    cc.overrides = ConfigOverrides(n);
    const std::size_t n_values = std::max<std::size_t>(1, c.sweep.values.size());
    for (std::size_t v = 0; v < n_values; ++v) {
      std::vector<std::string> set = base_set;
      for (std::size_t k = 0; k < c.sweep.keys.size(); ++k) {
        set.push_back(c.sweep.keys[k] + "=" + Number(c.sweep.base[k] * c.sweep.values[v]));
      }
      set.insert(set.end(), cc.overrides.begin(), cc.overrides.end());
      Scenario sc;
      try {
        sc = LoadScenarioFile(scenario_path, set);
      } catch (const InputError& e) {
        throw InputError(file, n.line(), n.path(),
                         "scenario '" + c.scenario + "' with this configuration" +
                             (c.sweep.values.empty() ? "" : " and sweep value " + Number(c.sweep.values[v])) +
                             ": " + e.what());
      }
      // A monitor needs both channels; a configuration that flies its own vehicle may fly
      // without FDI (the reference of a mission outcome).
      if (!sc.imu) n.Fail("the scenario with this configuration must have an imu");
      if (!c.fly_each && (!sc.fdi_gyro.enabled || !sc.fdi_accel.enabled)) {
        n.Fail("the scenario with this configuration must have both FDI channels enabled (only `fly: each` "
               "lets a configuration fly without FDI)");
      }
      if (c.mission.enabled && !(sc.guidance.enabled && sc.guidance.orbit)) {
        root.Child("mission").Fail("the campaign's scenario has no closed-loop orbit guidance (guidance.orbit) whose "
                                   "insertion it could score");
      }
      const int n_g = static_cast<int>(sc.imu->gyro_axes.rows());
      const int n_a = static_cast<int>(sc.imu->accel_axes.rows());
      if (c.faults.sensor_hi > std::min(n_g, n_a)) {
        root.Child("faults").Child("sensors").Fail("the IMU has only " + std::to_string(std::min(n_g, n_a)) + " sensors of a type");
      }
      if (c.faults.onset_s.hi >= sc.duration_s) {
        root.Child("faults").Child("onset_s").Fail("onsets must fall inside the flight (duration_s " +
                                                   Number(sc.duration_s) + ")");
      }
      cc.scenarios.push_back(std::move(sc));
    }
    c.configs.push_back(std::move(cc));
  }
  c.fly = c.fly_each ? 0 : -1;
  for (std::size_t i = 0; i < c.configs.size(); ++i) {
    if (c.configs[i].name == fly) {
      if (c.fly_each) root.Child("fly").Fail("'each' is ambiguous: a configuration has that name");
      c.fly = static_cast<int>(i);
    }
  }
  if (c.fly < 0) {
    root.Child("fly").Fail("must name one of the configurations or be 'each' ('" + fly + "' is none)");
  }
  root.Finish();
  return c;
}

RunDraw DrawRun(const Campaign& c, long index) {
  // Every draw is made on every run, in this order, so that each quantity's stream does not
  // depend on the others' outcomes.
  sensors::Rng rng(sensors::DeriveSeed(c.seed, 0xCA3A16, static_cast<std::uint64_t>(index)));
  RunDraw d;
  d.seed = rng.engine()() % 2000000001ULL;
  const CampaignFaults& f = c.faults;
  const double u_fault = rng.Uniform(), u_ch = rng.Uniform(), u_sensor = rng.Uniform(),
               u_type = rng.Uniform(), u_size = rng.Uniform(), u_onset = rng.Uniform();
  d.fault = !f.channels.empty() && u_fault < f.probability;
  const double onset_draw = f.onset_s.Draw(u_onset);
  d.reference_start_s = d.fault ? std::max(0.0, onset_draw - 10.0) : onset_draw;
  d.drawn_onset_s = onset_draw;
  if (d.fault) {
    auto pick = [](double u, std::size_t n) { return std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n))); };
    sensors::FaultSpec& s = d.spec;
    s.kind = f.channels[pick(u_ch, f.channels.size())];
    s.sensor_index = f.sensor_lo - 1 + static_cast<int>(pick(u_sensor, static_cast<std::size_t>(f.sensor_hi - f.sensor_lo + 1)));
    s.type = f.types[pick(u_type, f.types.size())];
    s.onset_s = f.onset_s.Draw(u_onset);
    const bool g = s.kind == sensors::SensorKind::Gyro;
    const double g0_mg = 1e-3 * dynamics::kG0;
    if (s.type == sensors::FaultType::Stuck) {
      d.size = std::numeric_limits<double>::quiet_NaN();  // none: the output holds its last value
    } else if (s.type == sensors::FaultType::Step) {
      d.size = (g ? f.step_gyro_deg_h : f.step_accel_mg).Draw(u_size);
      d.unit = g ? "deg_h" : "mg";
    } else {
      d.size = (g ? f.ramp_gyro_deg_h_per_s : f.ramp_accel_mg_per_s).Draw(u_size);
      d.unit = g ? "deg_h_per_s" : "mg_per_s";
    }
    s.magnitude = s.type == sensors::FaultType::Stuck ? 0.0 : d.size * (g ? sensors::kDegPerHourToRadPerS : g0_mg);
  }
  const dynamics::Dispersions& sg = c.dispersion_sigma;
  dynamics::Dispersions& x = d.dispersions;
  x.thrust_scale = sg.thrust_scale * rng.Normal();
  x.isp_scale = sg.isp_scale * rng.Normal();
  x.dry_mass_scale = sg.dry_mass_scale * rng.Normal();
  for (int i = 0; i < 3; ++i) x.cg_offset_m[i] = sg.cg_offset_m[i] * rng.Normal();
  x.aero_axial_scale = sg.aero_axial_scale * rng.Normal();
  x.aero_normal_scale = sg.aero_normal_scale * rng.Normal();
  x.aero_moment_scale = sg.aero_moment_scale * rng.Normal();
  // Relative dispersions stay above -1 (a 0.5 sigma cap makes that a > 2-sigma tail only).
  for (double* v : {&x.thrust_scale, &x.isp_scale, &x.dry_mass_scale, &x.aero_axial_scale,
                    &x.aero_normal_scale, &x.aero_moment_scale}) {
    *v = std::max(*v, -0.9);
  }
  return d;
}

Scenario CampaignRunScenario(const Campaign& c, long index, RunDraw* draw, int config) {
  const RunDraw d = DrawRun(c, index);
  Scenario s = c.configs[static_cast<std::size_t>(config < 0 ? c.fly : config)].scenarios[c.SweepIndex(index)];
  s.name = c.name + "_run" + std::to_string(index);
  s.seed = d.seed;
  s.imu->faults.clear();
  if (d.fault) s.imu->faults.push_back(d.spec);
  if (d.dispersions.any() || c.dispersion_sigma.any()) {
    s.dispersions = d.dispersions;
    s.truth.vehicle = dynamics::ApplyDispersions(s.nominal_vehicle, d.dispersions);
  }
  if (draw) *draw = d;
  return s;
}

nlohmann::json CampaignIdentity(const Campaign& c, const std::string& program) {
  nlohmann::json doc = c.document;
  doc.erase("runs");
  std::vector<std::string> set = c.scenario_set;
  set.push_back("output.kml=false");
  return {{"campaign", doc},
          {"scenario", ResolvedScenarioDocument(ResolveScenario(c.file, c.scenario), set)},
          {"program", program}};
}

namespace {
std::string Short(const nlohmann::json& j) {
  if (j.is_null()) return "(absent)";
  std::string s = j.is_string() ? j.get<std::string>() : j.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

void Diff(const nlohmann::json& a, const nlohmann::json& b, const std::string& path,
          std::vector<std::string>* out, std::size_t max) {
  if (out->size() >= max || a == b) return;
  if (a.is_object() && b.is_object()) {
    std::set<std::string> keys;
    for (const auto& [k, v] : a.items()) keys.insert(k);
    for (const auto& [k, v] : b.items()) keys.insert(k);
    for (const auto& k : keys) {
      Diff(a.contains(k) ? a[k] : nlohmann::json(), b.contains(k) ? b[k] : nlohmann::json(),
           path.empty() ? k : path + "." + k, out, max);
    }
    return;
  }
  if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (std::size_t i = 0; i < a.size(); ++i) Diff(a[i], b[i], path + "[" + std::to_string(i) + "]", out, max);
    return;
  }
  out->push_back(path + ": " + Short(a) + " -> " + Short(b));
}
}  // namespace

std::vector<std::string> IdentityDifferences(const nlohmann::json& was, const nlohmann::json& now, std::size_t max) {
  std::vector<std::string> out;
  Diff(was, now, "", &out, max);
  return out;
}

std::string CampaignRunsHeader(const Campaign& c) {
  return "run,config,sweep_value,seed,flown,fault,fault_channel,fault_sensor,fault_type,fault_size,fault_unit,"
         "onset_s,detected,detected_s,delay_s,isolated_sensor,isolation_correct,fa_samples,samples,"
         "mission_false_alarm,peak_fault_free,peak_after_fault,nav_error_end_m,status,"
         "fa_samples_gyro,samples_gyro,fa_samples_accel,samples_accel,excluded_at_onset" +
         SampleWindowColumns(c) + MissionColumns(c);
}

namespace {

// Flies a loop to its end; false when the flight failed (an exception).
bool FlyToEnd(ClosedLoop& loop, OrbitReport* orbit) {
  try {
    std::vector<dynamics::SimEvent> events;
    while (!loop.finished()) {
      loop.Step(&events);
      if (orbit) orbit->AfterTick(loop, events);
      events.clear();
    }
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

void SetWindows(const Campaign& c, const RunDraw& d, FdiMonitor* m) {
  if (!m) return;
  m->SetReferenceWindow(d.reference_start_s, d.reference_start_s + 10.0);
  if (!c.sample_windows.empty()) m->SetSampleWindows(SampleWindowTimes(c, d));
}

// A channel's figures; a channel without FDI (a configuration flying without it) never
// alarms, detects or isolates and has no decision samples.
FdiMonitor::CampaignFigures FiguresOf(const Campaign& c, const FdiMonitor* m) {
  if (m) return m->Figures();
  FdiMonitor::CampaignFigures f;
  f.windows.resize(c.sample_windows.size());
  return f;
}

// One runs.csv row of configuration k. `ins`: the flown row's insertion (null: a monitor's
// row, or a failed flight).
std::string RunRow(const Campaign& c, long index, const RunDraw& d, std::size_t k, bool flown,
                   const FdiMonitor::CampaignFigures& fg, const FdiMonitor::CampaignFigures& fa, double nav_end,
                   bool ok, const Insertion* ins) {
  const bool g = d.spec.kind == sensors::SensorKind::Gyro;
  const FdiMonitor::CampaignFigures& ff = g ? fg : fa;  // the faulty channel's
  std::ostringstream r;
  r << index << ',' << c.configs[k].name << ','
    << (c.sweep.values.empty() ? "" : Number(c.sweep.values[c.SweepIndex(index)])) << ',' << d.seed << ','
    << (flown ? 1 : 0) << ',' << (d.fault ? 1 : 0) << ',';
  if (d.fault) {
    const bool detected = ff.detected_s >= 0.0;
    r << sensors::ToString(d.spec.kind) << ',' << d.spec.sensor_index + 1 << ',' << sensors::ToString(d.spec.type)
      << ',' << Number(d.size) << ',' << d.unit << ',' << Number(d.spec.onset_s) << ',' << (detected ? 1 : 0)
      << ',' << (detected ? Number(ff.detected_s) : "") << ','
      << (detected ? Number(ff.detected_s - d.spec.onset_s) : "") << ',' << ff.isolated_sensor << ','
      << (ff.isolated_sensor == d.spec.sensor_index + 1 ? 1 : 0) << ',';
  } else {
    r << ",0,,0,,,0,,,0,0,";
  }
  const long fa_samples = fg.fa_samples + fa.fa_samples, samples = fg.samples + fa.samples;
  r << fa_samples << ',' << samples << ',' << (fa_samples > 0 ? 1 : 0) << ','
    << Number(std::max(fg.peak_fault_free, fa.peak_fault_free)) << ','
    << (d.fault && ff.peak_after_fault >= 0.0 ? Number(ff.peak_after_fault) : "") << ',' << Number(nav_end) << ','
    << (ok ? "ok" : "failed") << ',' << fg.fa_samples << ',' << fg.samples << ',' << fa.fa_samples << ','
    << fa.samples << ',' << (d.fault && ff.excluded_at_onset ? 1 : 0) << SampleWindowCells(c, d, fg, fa)
    << MissionCells(c, ok ? ins : nullptr) << '\n';
  return r.str();
}

// `fly: each`: every configuration flies its own vehicle on the run's draws.
std::string FlyEach(const Campaign& c, long index) {
  std::string rows;
  for (std::size_t k = 0; k < c.configs.size(); ++k) {
    RunDraw d;
    const Scenario s = CampaignRunScenario(c, index, &d, static_cast<int>(k));
    ClosedLoop loop(s);
    loop.DisableShadowNavigation();
    SetWindows(c, d, loop.fdi_gyro());
    SetWindows(c, d, loop.fdi_accel());
    OrbitReport orbit(s);
    const bool ok = FlyToEnd(loop, c.mission.enabled ? &orbit : nullptr);
    rows += RunRow(c, index, d, k, true, FiguresOf(c, loop.fdi_gyro()), FiguresOf(c, loop.fdi_accel()),
                   loop.nav_error().position_ned_m.norm(), ok, &orbit.insertion());
  }
  return rows;
}

}  // namespace

std::string FlyCampaignRun(const Campaign& c, long index) {
  if (c.fly_each) return FlyEach(c, index);
  RunDraw d;
  const Scenario s = CampaignRunScenario(c, index, &d);
  ClosedLoop loop(s);
  loop.DisableShadowNavigation();  // runs.csv has no end_error_without_fdi
  std::vector<Scenario::FdiChannelSpec> g, a;
  for (std::size_t k = 0; k < c.configs.size(); ++k) {
    g.push_back(c.configs[k].scenarios[c.SweepIndex(index)].fdi_gyro);
    a.push_back(c.configs[k].scenarios[c.SweepIndex(index)].fdi_accel);
    if (static_cast<int>(k) == c.fly) g.back().enabled = a.back().enabled = false;  // the loop's own
    // A plain GLT's row uses only FD: its compensation filter would never be read.
    for (Scenario::FdiChannelSpec* spec : {&g.back(), &a.back()}) {
      if (spec->config.decide == fdi::ChannelConfig::Decide::Raw) spec->config.compensate = false;
    }
  }
  loop.AddMonitors(g, a);
  for (std::size_t k = 0; k < c.configs.size(); ++k) {
    const bool flown = static_cast<int>(k) == c.fly;
    SetWindows(c, d, flown ? loop.fdi_gyro() : loop.monitor_gyro(k));
    SetWindows(c, d, flown ? loop.fdi_accel() : loop.monitor_accel(k));
  }
  OrbitReport orbit(s);
  const bool ok = FlyToEnd(loop, c.mission.enabled ? &orbit : nullptr);
  const double nav_end = loop.nav_error().position_ned_m.norm();
  std::string rows;
  for (std::size_t k = 0; k < c.configs.size(); ++k) {
    // The flying configuration's monitors are the loop's own.
    const bool flown = static_cast<int>(k) == c.fly;
    const FdiMonitor* mg = flown ? loop.fdi_gyro() : loop.monitor_gyro(k);
    const FdiMonitor* ma = flown ? loop.fdi_accel() : loop.monitor_accel(k);
    rows += RunRow(c, index, d, k, flown, FiguresOf(c, mg), FiguresOf(c, ma), nav_end, ok,
                   flown ? &orbit.insertion() : nullptr);
  }
  return rows;
}

namespace {

json Rate(long k, long n) { return RateJson(k, n); }

}  // namespace

json RateJson(long k, long n) {
  const auto w = montecarlo::WilsonInterval(k, n);
  return {{"k", k}, {"n", n}, {"rate", n > 0 ? json(w.rate) : json(nullptr)}, {"ci95", {w.lo, w.hi}}};
}

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string CsvNumber(double v) {
  if (std::isnan(v)) return "";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

json SummarizeCampaign(const Campaign& c, const std::string& runs_csv_path) {
  std::ifstream in(runs_csv_path);
  if (!in) throw std::runtime_error(runs_csv_path + ": cannot read");
  std::string line;
  std::getline(in, line);
  if (line != CampaignRunsHeader(c)) throw std::runtime_error(runs_csv_path + ": unexpected header");
  std::vector<std::string> head = SplitCsvLine(line);
  std::map<std::string, int> col;
  for (std::size_t i = 0; i < head.size(); ++i) col[head[i]] = static_cast<int>(i);
  struct Acc {
    // faulty: all runs with a fault; excluded: of those, faults on a sensor the configuration
    // had already excluded at the onset (nothing left to detect). Detection and isolation
    // rates are over the others (faulty - excluded).
    long runs = 0, failed = 0, faulty = 0, excluded = 0, detected = 0, correct = 0, wrong = 0, mission_fa = 0;
    long fa_samples = 0, samples = 0;
    long fa_g = 0, n_g = 0, fa_a = 0, n_a = 0;
    std::vector<double> delays, peak_ff, peak_after;
    SampleWindowTotals windows;
    MissionTotals mission;  // over flown rows
  };
  std::map<std::string, Acc> acc;
  std::map<std::pair<std::string, std::string>, Acc> by_value;  // (config, sweep value)
  std::set<long> run_ids;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto v = SplitCsvLine(line);
    if (v.size() != head.size()) throw std::runtime_error(runs_csv_path + ": malformed row: " + line);
    auto get = [&](const char* k) -> const std::string& { return v[static_cast<std::size_t>(col.at(k))]; };
    run_ids.insert(std::stol(get("run")));
    for (Acc* ap : {&acc[get("config")], &by_value[{get("config"), get("sweep_value")}]}) {
    Acc& a = *ap;
    ++a.runs;
    if (get("status") != "ok") {
      ++a.failed;
      continue;
    }
    a.fa_samples += std::stol(get("fa_samples"));
    a.samples += std::stol(get("samples"));
    a.fa_g += std::stol(get("fa_samples_gyro"));
    a.n_g += std::stol(get("samples_gyro"));
    a.fa_a += std::stol(get("fa_samples_accel"));
    a.n_a += std::stol(get("samples_accel"));
    a.mission_fa += std::stol(get("mission_false_alarm"));
    a.peak_ff.push_back(std::stod(get("peak_fault_free")));
    if (!c.sample_windows.empty()) {
      try {
        a.windows.Add(c, get("fault") == "1", [&](const std::string& k) -> const std::string& { return get(k.c_str()); });
      } catch (const std::runtime_error& e) {
        throw std::runtime_error(runs_csv_path + ": " + e.what() + " in row: " + line);
      }
    }
    if (c.mission.enabled && get("flown") == "1") {
      try {
        a.mission.Add(get("fault") == "1", [&](const std::string& k) -> const std::string& { return get(k.c_str()); });
      } catch (const std::runtime_error& e) {
        throw std::runtime_error(runs_csv_path + ": " + e.what() + " in row: " + line);
      }
    }
    if (get("fault") == "1") {
      ++a.faulty;
      if (get("excluded_at_onset") == "1") {
        ++a.excluded;
        continue;
      }
      if (get("detected") == "1") {
        ++a.detected;
        a.delays.push_back(std::stod(get("delay_s")));
      }
      if (get("isolation_correct") == "1") ++a.correct;
      else if (get("isolated_sensor") != "0") ++a.wrong;
      a.peak_after.push_back(get("peak_after_fault").empty() ? 0.0 : std::stod(get("peak_after_fault")));
    }
    }
  }
  std::vector<double> scales;
  for (int e = -8; e <= 40; ++e) scales.push_back(std::pow(10.0, e / 8.0));  // 0.1 .. 1e5
  json configs = json::array();
  for (std::size_t ci = 0; ci < c.configs.size(); ++ci) {
    const CampaignConfig& cc = c.configs[ci];
    const Acc& a = acc[cc.name];
    const long ok = a.runs - a.failed;
    const long at = a.faulty - a.excluded;  // faults the configuration could still see
    json roc = json::array();
    for (const auto& p : montecarlo::Roc(a.peak_ff, a.peak_after, scales)) {
      roc.push_back({{"threshold_scale", p.threshold},
                     {"false_alarm_rate", std::isnan(p.false_alarm_rate) ? json(nullptr) : json(p.false_alarm_rate)},
                     {"detection_rate", std::isnan(p.detection_rate) ? json(nullptr) : json(p.detection_rate)}});
    }
    json delay = nullptr;
    if (!a.delays.empty()) {
      const auto s = montecarlo::Summarize(a.delays);
      delay = {{"n", s.n}, {"median", s.median}, {"p95", s.p95}, {"mean", s.mean}, {"min", s.min}, {"max", s.max}};
    }
    json sweep = json::array();
    for (const double v : c.sweep.values) {
      const Acc& b = by_value[{cc.name, Number(v)}];
      json dl = nullptr;
      if (!b.delays.empty()) dl = montecarlo::Median(b.delays);
      const long bt = b.faulty - b.excluded;
      sweep.push_back({{"value", v}, {"runs", b.runs}, {"faulty_runs", b.faulty},
                       {"excluded_at_onset", b.excluded},
                       {"per_sample_false_alarm", Rate(b.fa_samples, b.samples)},
                       {"per_sample_false_alarm_gyro", Rate(b.fa_g, b.n_g)},
                       {"per_sample_false_alarm_accel", Rate(b.fa_a, b.n_a)},
                       {"per_mission_false_alarm", Rate(b.mission_fa, b.runs - b.failed)},
                       {"missed_detection", Rate(bt - b.detected, bt)},
                       {"correct_isolation", Rate(b.correct, bt)},
                       {"detection_delay_median_s", dl}});
      if (!c.sample_windows.empty()) sweep.back()["per_sample_windows"] = b.windows.Json(c);
    }
    configs.push_back({{"name", cc.name},
                       {"by_sweep_value", sweep},
                       {"flies", c.Flies(ci)},
                       {"mission", c.mission.enabled && c.Flies(ci) ? a.mission.Json() : json(nullptr)},
                       {"runs", a.runs},
                       {"failed_runs", a.failed},
                       {"faulty_runs", a.faulty},
                       {"excluded_at_onset", Rate(a.excluded, a.faulty)},
                       {"faulty_runs_scored", a.faulty - a.excluded},
                       {"per_sample_false_alarm", Rate(a.fa_samples, a.samples)},
                       {"per_sample_false_alarm_gyro", Rate(a.fa_g, a.n_g)},
                       {"per_sample_false_alarm_accel", Rate(a.fa_a, a.n_a)},
                       {"per_mission_false_alarm", Rate(a.mission_fa, ok)},
                       {"missed_detection", Rate(at - a.detected, at)},
                       {"correct_isolation", Rate(a.correct, at)},
                       {"wrong_isolation", Rate(a.wrong, at)},
                       {"detection_delay_s", delay},
                       {"roc", roc}});
    if (!c.sample_windows.empty()) configs.back()["per_sample_windows"] = a.windows.Json(c);
  }
  std::string notes =
      "rates with 95 % Wilson score intervals; per-sample false alarms treat samples as "
      "independent (they are correlated in time, so that interval is optimistic); the fault-free "
      "part of a run is the whole flight without a fault, else the time before the onset";
  if (!c.sample_windows.empty()) {
    notes += "; per_sample_windows: samples of one statistic per tick with no persistence, [onset + from_onset_s, "
             "onset + to_onset_s) of the run's drawn onset, counted as independent trials although they are not (the "
             "compensated statistic is correlated in time, the raw one through the motion-dependent parity error), so "
             "their Wilson intervals are optimistic; fault-free runs: both channels' samples, false alarms; faulty "
             "runs: after the onset the faulty channel's samples while the fault acts and its sensor is trusted, "
             "detections; before it both channels' samples, false alarms";
  }
  return {{"campaign", c.name},
          {"file", c.file},
          {"scenario", c.scenario},
          {"seed", c.seed},
          {"sweep", c.sweep.values.empty() ? json(nullptr)
                                           : json({{"name", c.sweep.name}, {"keys", c.sweep.keys},
                                                   {"base", c.sweep.base}, {"values", c.sweep.values}})},
          {"fly", c.fly_each ? std::string("each") : c.configs[static_cast<std::size_t>(c.fly)].name},
          {"mission_tolerances", MissionTolerancesJson(c)},
          {"runs_planned", c.runs},
          {"runs_completed", static_cast<long>(run_ids.size())},
          {"notes", notes},
          {"configurations", configs}};
}

std::string CampaignTable(const json& summary) {
  std::ostringstream o;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-12s %6s %6s %6s %5s %12s %12s %12s %12s %10s %10s\n", "config", "runs", "failed",
                "faulty", "excl", "missed", "correct_iso", "mission_FA", "sample_FA", "delay_med", "delay_p95");
  o << buf;
  auto rate = [](const json& r) {
    char b[32];
    if (r["rate"].is_null()) return std::string("-");
    std::snprintf(b, sizeof b, "%.4f", r["rate"].get<double>());
    return std::string(b);
  };
  for (const auto& c : summary["configurations"]) {
    const json& d = c["detection_delay_s"];
    char dm[32] = "-", dp[32] = "-";
    if (!d.is_null()) {
      std::snprintf(dm, sizeof dm, "%.2f", d["median"].get<double>());
      std::snprintf(dp, sizeof dp, "%.2f", d["p95"].get<double>());
    }
    std::snprintf(buf, sizeof buf, "%-12s %6ld %6ld %6ld %5ld %12s %12s %12s %12s %10s %10s\n",
                  (c["name"].get<std::string>() + (c["flies"].get<bool>() ? "*" : "")).c_str(),
                  c["runs"].get<long>(), c["failed_runs"].get<long>(), c["faulty_runs"].get<long>(), c["excluded_at_onset"]["k"].get<long>(),
                  rate(c["missed_detection"]).c_str(),
                  rate(c["correct_isolation"]).c_str(), rate(c["per_mission_false_alarm"]).c_str(),
                  rate(c["per_sample_false_alarm"]).c_str(), dm, dp);
    o << buf;
  }
  o << "(* flies the vehicle (with `fly: each`, every configuration its own); failed: flights that ended in an error (runs.csv status), left out of\n"
       "every rate; excl: faults on a sensor that configuration had already excluded at the onset,\n"
       "left out of missed and isolation rates; rates as fractions, 95 % Wilson intervals in\n"
       "summary.json)\n";
  o << SampleWindowTable(summary);
  o << MissionTable(summary);
  if (!summary["sweep"].is_null()) {
    o << "\nby " << summary["sweep"]["name"].get<std::string>() << ":\n";
    std::snprintf(buf, sizeof buf, "%-12s %10s %6s %12s %12s %12s %12s\n", "config", "value", "runs",
                  "gyro_smp_FA", "accel_smp_FA", "mission_FA", "missed");
    o << buf;
    for (const auto& c : summary["configurations"]) {
      for (const auto& v : c["by_sweep_value"]) {
        std::snprintf(buf, sizeof buf, "%-12s %10g %6ld %12s %12s %12s %12s\n", c["name"].get<std::string>().c_str(),
                      v["value"].get<double>(), v["runs"].get<long>(), rate(v["per_sample_false_alarm_gyro"]).c_str(),
                      rate(v["per_sample_false_alarm_accel"]).c_str(),
                      rate(v["per_mission_false_alarm"]).c_str(), rate(v["missed_detection"]).c_str());
        o << buf;
      }
    }
  }
  return o.str();
}

}  // namespace rocketsim::scenarios
