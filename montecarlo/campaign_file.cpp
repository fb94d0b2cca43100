#include "montecarlo/campaign_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "input/yaml_reader.h"
#include "montecarlo/campaign_draw.h"
#include "montecarlo/campaign_mission.h"
#include "montecarlo/campaign_summary.h"
#include "montecarlo/campaign_windows.h"
#include "scenarios/loader.h"
#include "scenarios/schema.h"
#include "scenarios/section_readers.h"

namespace rocketsim::montecarlo {

using nlohmann::json;

namespace {

// A list of strings; of the declared choices, if the key has any.
std::vector<std::string> Strings(const input::Node& parent, const std::string& key) {
  const std::vector<std::string>& allowed = parent.Declaration(key).choices;
  const input::Node n = parent.Child(key);
  if (!n.IsSequence() || n.size() == 0) n.Fail("must be a non-empty list");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const input::Node e = n.Element(i);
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

UniformRange ReadRange(const input::Node& n, const std::string& key) {
  const std::vector<double> v = n.Numbers(key);
  if (v.size() != 2 || v[1] < v[0]) n.Child(key).Fail("must be [low, high] with low <= high");
  return {v[0], v[1]};
}

// A configuration's overrides, as the campaign file's own nodes (so that an error in one
// names the file, line and key where it is written): its keys apply to both channels' fdi
// sections, those under `gyro:` / `accel:` to one.
std::vector<input::Override> ConfigOverrides(const input::Node& n, const std::string& file) {
  std::vector<input::Override> out;
  const auto add = [&](const std::string& path, const YAML::Node& value, const std::string& key) {
    const int line = value.Mark().is_null() ? n.line() : value.Mark().line + 1;
    out.push_back({path, value, {file, line, n.path() + "." + key}});
  };
  for (const auto& kv : n.raw()) {
    const std::string key = kv.first.as<std::string>();
    if (key == "name" || key == "calibrate" || key == "false_alarm_per_mission" ||
        key == "false_alarm_per_sample")
      continue;  // the campaign's, not the scenario's
    if (key == "gyro" || key == "accel") {
      if (!kv.second.IsMap()) n.Child(key).Fail("must be a map of FDI channel keys");
      for (const auto& c : kv.second) {
        const std::string k = c.first.as<std::string>();
        add("fdi." + key + "." + k, c.second, key + "." + k);
      }
      continue;
    }
    for (const char* ch : {"gyro", "accel"})
      add(std::string("fdi.") + ch + "." + key, kv.second, key);
  }
  return out;
}

// The campaign's `set:` entries as overrides from the campaign file (line and key set[i]).
std::vector<input::Override> SetOverrides(const input::Node& root,
                                          const std::vector<std::string>& set,
                                          const std::string& file) {
  std::vector<input::Override> out;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const input::Node e = root.Child("set").Element(i);
    const std::string key = "set[" + std::to_string(i) + "]";
    input::Override o;
    try {
      o = input::ParseOverride(set[i]);
    } catch (const input::InputError& err) {
      throw input::InputError(file, e.line(), key, err.rule());
    }
    o.source = {file, e.line(), key + " (" + o.path + ")"};
    out.push_back(std::move(o));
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

Campaign LoadCampaign(const std::string& path, long runs,
                      const std::vector<std::string>& extra_set) {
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
    text = scenarios::EmbeddedScenarioText("campaigns/" + name);
    if (text.empty() || name.find('/') != std::string::npos) {
      throw input::InputError(
          path, 0, "",
          "no such campaign file, and no shipped campaign of that name (shipped: " +
              input::Join(scenarios::EmbeddedCampaignNames()) + ")");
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
  return !scenarios::EmbeddedScenarioText("campaigns/" + name).empty() &&
         scenarios::EmbeddedScenarioText(name).empty();
}

namespace {

// A physical size range of step: or ramp: (`distribution` read by the caller).
SizeRange ReadSizeRange(const input::Node& n, const std::string& key,
                        SizeRange::Distribution dist) {
  const UniformRange r = ReadRange(n, key);
  if (dist == SizeRange::Distribution::LogUniform && !(r.lo > 0.0))
    n.Child(key).Fail("distribution log_uniform needs low > 0");
  return {r.lo, r.hi, dist};
}

SizeRange::Distribution ReadDistribution(const input::Node& n) {
  return n.Choice("distribution") == "log_uniform" ? SizeRange::Distribution::LogUniform
                                                   : SizeRange::Distribution::Uniform;
}

// faults.size: sizes in min_step units (unit min_step) or the yardstick of physical sizes.
void ReadFaultSize(const input::Node& f, CampaignFaults* cf) {
  if (auto z = f.OptionalChild("size")) {
    cf->size_in_min_step = z->Choice("unit") == "min_step";
    if (cf->size_in_min_step) {
      const std::vector<double> r = z->Numbers("range");
      if (r.size() != 2) z->Child("range").Fail("must be [low, high] with 0 < low < high");
      cf->size_min_step = {r[0], r[1], ReadDistribution(*z)};
      for (const char* k : {"step", "ramp"}) {
        if (f.Has(k))
          f.Child(k).Fail(
              "not with size.unit min_step (the sizes are size.range, in min_step units)");
      }
    } else {
      for (const char* k : {"distribution", "range"}) {
        if (z->Has(k))
          z->Child(k).Fail(
              "only with unit min_step (physical sizes and their distribution are in step: and "
              "ramp:)");
      }
    }
    cf->min_step.pfa = z->Number("pfa");
    cf->min_step.pd = z->Number("pd");
    cf->min_step.ramp_time_s = z->Number("ramp_time_s");
    z->Finish();
  }
  if (f.Has("size_bins_min_step")) cf->size_bins_min_step = f.Numbers("size_bins_min_step");
}

// The physical ranges of step: and ramp: for the types and channels drawn.
void ReadPhysicalSizes(const input::Node& f, CampaignFaults* cf) {
  const bool g =
      std::count(cf->channels.begin(), cf->channels.end(), sensors::SensorKind::Gyro) > 0;
  const bool a =
      std::count(cf->channels.begin(), cf->channels.end(), sensors::SensorKind::Accel) > 0;
  auto sizes = [&](const char* type, const char* gkey, const char* akey, SizeRange* gr,
                   SizeRange* ar) {
    const bool used = std::count(cf->types.begin(), cf->types.end(),
                                 std::string(type) == "step" ? sensors::FaultType::Step
                                                             : sensors::FaultType::Ramp) > 0;
    if (!used) return;
    const input::Node s = f.Child(type);
    const SizeRange::Distribution dist = ReadDistribution(s);
    // Fault sizes up to 1e6 deg/h (280 deg/s) and 1e6 mg (1,000 g), or per second for ramps.
    if (g) *gr = ReadSizeRange(s, gkey, dist);
    if (a) *ar = ReadSizeRange(s, akey, dist);
    s.Finish();
  };
  sizes("step", "gyro_deg_h", "accel_mg", &cf->step_gyro_deg_h, &cf->step_accel_mg);
  sizes("ramp", "gyro_deg_h_per_s", "accel_mg_per_s", &cf->ramp_gyro_deg_h_per_s,
        &cf->ramp_accel_mg_per_s);
}

CampaignFaults ReadFaults(const input::Node& f) {
  CampaignFaults cf;
  cf.probability = f.Number("probability");
  for (const auto& s : Strings(f, "channels")) {
    cf.channels.push_back(s == "gyro" ? sensors::SensorKind::Gyro : sensors::SensorKind::Accel);
  }
  const std::vector<double> sn = f.Numbers("sensors");
  if (sn.size() != 2 || sn[1] < sn[0] || sn[0] != std::floor(sn[0]) || sn[1] != std::floor(sn[1])) {
    f.Child("sensors").Fail("must be [first, last], whole sensor numbers, first <= last");
  }
  cf.sensor_lo = static_cast<int>(sn[0]);
  cf.sensor_hi = static_cast<int>(sn[1]);
  for (const auto& s : Strings(f, "types")) {
    cf.types.push_back(s == "step"   ? sensors::FaultType::Step
                       : s == "ramp" ? sensors::FaultType::Ramp
                                     : sensors::FaultType::Stuck);
  }
  cf.onset_s = ReadRange(f, "onset_s");
  ReadFaultSize(f, &cf);
  if (!cf.size_in_min_step) ReadPhysicalSizes(f, &cf);
  f.Finish();
  return cf;
}

CampaignSweep ReadSweep(const input::Node& sw) {
  CampaignSweep sweep;
  sweep.name = sw.String("name");
  sweep.keys = Strings(sw, "keys");
  sweep.base = sw.Numbers("base");
  sweep.values = sw.Numbers("values");
  if (sweep.base.size() != sweep.keys.size()) sw.Child("base").Fail("needs one base value per key");
  sw.Finish();
  return sweep;
}

// What a configuration's scenarios are loaded with: the campaign's text (its nodes are parsed
// again for each load: an override that walks into a map another one set changes that map,
// which must not reach the next configuration), its file, the overrides of the command line.
struct CampaignSource {
  const std::string& text;
  const std::string& file;
  const std::vector<std::string>& extra_set;
  std::string scenario_path;
};

// The overrides of configuration i with sweep value v, in the order they apply.
// A false-alarm budget in map n (Kind::None when it gives none).
FalseAlarmBudget ReadBudget(const input::Node& n) {
  FalseAlarmBudget b;
  const bool mission = n.Has("false_alarm_per_mission"), sample = n.Has("false_alarm_per_sample");
  if (mission && sample)
    n.Child("false_alarm_per_sample").Fail("give one budget: not with false_alarm_per_mission");
  if (mission) b = {FalseAlarmBudget::Kind::PerMission, n.Number("false_alarm_per_mission")};
  if (sample) b = {FalseAlarmBudget::Kind::PerSample, n.Number("false_alarm_per_sample")};
  return b;
}

CampaignCalibration ReadCalibration(const input::Node& root) {
  CampaignCalibration cal;
  if (auto n = root.OptionalChild("calibration")) {
    cal.runs = n->Integer("runs");
    cal.budget = ReadBudget(*n);
    n->Finish();
  }
  return cal;
}

// The budget configuration n (scenario sc) is calibrated to.
FalseAlarmBudget ConfigBudget(const Campaign& c, const input::Node& root, const input::Node& n,
                              const flight::Scenario& sc) {
  const FalseAlarmBudget own = ReadBudget(n);
  const bool calibrate = n.Bool("calibrate");
  const bool fdi = sc.fdi_gyro.enabled || sc.fdi_accel.enabled;
  const char* key = own.kind == FalseAlarmBudget::Kind::PerSample ? "false_alarm_per_sample"
                                                                  : "false_alarm_per_mission";
  if (own.Calibrates()) {
    if (!calibrate) n.Child(key).Fail("a budget with calibrate: false means nothing");
    if (!fdi) n.Child(key).Fail("the configuration has no FDI channel to calibrate");
    if (c.calibration.runs == 0)
      n.Child(key).Fail("needs the campaign's calibration section (its runs)");
    return own;
  }
  if (!calibrate || !fdi) return {};
  if (c.calibration.runs > 0 && !c.calibration.budget.Calibrates())
    root.Child("calibration")
        .Fail("states no budget and configuration '" + n.String("name") +
              "' neither (false_alarm_per_mission or false_alarm_per_sample)");
  return c.calibration.budget;
}

// A per-mission budget's order statistic must exist on each sweep value's flights: the
// (1 - a)(N + 1)-th smallest peak, a the budget over the channels (campaign_calibration.h).
void CheckCalibrationRuns(const Campaign& c, const input::Node& root) {
  const long values = static_cast<long>(std::max<std::size_t>(1, c.sweep.values.size()));
  const long per_value = c.calibration.runs / values;
  for (const auto& k : c.configs) {
    if (k.budget.kind != FalseAlarmBudget::Kind::PerMission) continue;
    const double a = k.budget.value / 2.0;
    const long need = static_cast<long>(std::ceil(1.0 / a - 1.0 - 1e-9));
    if (per_value < need) {
      root.Child("calibration")
          .Child("runs")
          .Fail("configuration '" + k.name + "' needs at least " + std::to_string(need) +
                " calibration flights" + (values > 1 ? " per sweep value" : "") +
                " for its budget of " + Number(k.budget.value) + " per mission (" + Number(a) +
                " per channel), found " + std::to_string(per_value));
    }
  }
}

std::vector<input::Override> RunOverrides(const CampaignSource& src, const Campaign& c,
                                          const input::Node& root, std::size_t i, std::size_t v) {
  const input::Node again =
      scenarios::ParseDocument(src.text, src.file, scenarios::Document::Campaign);
  std::vector<input::Override> set = SetOverrides(again, c.scenario_set, src.file);
  set.push_back(input::ParseOverride("output.kml=false"));
  for (auto& o : scenarios::ParseOverrides(src.extra_set)) set.push_back(std::move(o));
  for (std::size_t k = 0; k < c.sweep.keys.size(); ++k) {
    input::Override o =
        input::ParseOverride(c.sweep.keys[k] + "=" + Number(c.sweep.base[k] * c.sweep.values[v]));
    o.source = {src.file, root.Child("sweep").line(), "sweep"};
    set.push_back(std::move(o));
  }
  for (auto& o : ConfigOverrides(again.Child("configurations").Element(i), src.file))
    set.push_back(std::move(o));
  return set;
}

// The scenario configuration n (the i-th) flies with sweep value v, checked against what the
// campaign asks of it.
flight::Scenario ConfigScenario(const CampaignSource& src, const Campaign& c,
                                const input::Node& root, const input::Node& n, std::size_t i,
                                std::size_t v) {
  flight::Scenario sc;
  try {
    sc = scenarios::LoadScenarioFileWithOverrides(src.scenario_path,
                                                  RunOverrides(src, c, root, i, v));
  } catch (const input::InputError& e) {
    // An error in a value of this file, or of --set, already names where it was written.
    if (e.file() == src.file || e.file() == "--set") throw;
    throw input::InputError(
        src.file, n.line(), n.path(),
        "scenario '" + c.scenario + "' with this configuration" +
            (c.sweep.values.empty() ? "" : " and sweep value " + Number(c.sweep.values[v])) + ": " +
            e.what());
  }
  // A monitor needs both channels; a configuration that flies its own vehicle may fly
  // without FDI (the reference of a mission outcome).
  if (!sc.imu) n.Fail("the scenario with this configuration must have an imu");
  if (!c.fly_each && (!sc.fdi_gyro.enabled || !sc.fdi_accel.enabled)) {
    n.Fail(
        "the scenario with this configuration must have both FDI channels enabled (only `fly: "
        "each` lets a configuration fly without FDI)");
  }
  if (c.mission.enabled && !(sc.guidance.enabled && sc.guidance.orbit)) {
    root.Child("mission").Fail(
        "the campaign's scenario has no closed-loop orbit guidance (guidance.orbit) whose "
        "insertion it could score");
  }
  const int n_g = static_cast<int>(sc.imu->gyro_axes.rows());
  const int n_a = static_cast<int>(sc.imu->accel_axes.rows());
  if (c.faults.sensor_hi > std::min(n_g, n_a)) {
    root.Child("faults").Child("sensors").Fail(
        "the IMU has only " + std::to_string(std::min(n_g, n_a)) + " sensors of a type");
  }
  if (c.faults.onset_s.hi >= sc.duration_s) {
    root.Child("faults").Child("onset_s").Fail("onsets must fall inside the flight (duration_s " +
                                               Number(sc.duration_s) + ")");
  }
  return sc;
}

CampaignConfig ReadConfiguration(const CampaignSource& src, const Campaign& c,
                                 const input::Node& root, std::size_t i) {
  const input::Node n = root.Child("configurations").Element(i);
  if (!n.IsMap()) n.Fail("must be a map with a name and FDI channel keys");
  CampaignConfig cc;
  cc.name = n.String("name");
  if (cc.name.empty() || cc.name.find_first_of(",\"\n ") != std::string::npos) {
    n.Child("name").Fail("must be a non-empty name without spaces, commas or quotes");
  }
  for (const auto& o : c.configs) {
    if (o.name == cc.name)
      n.Child("name").Fail("configuration names must be unique: '" + cc.name + "' repeats");
  }
  cc.overrides = ConfigOverrides(n, src.file);
  const std::size_t n_values = std::max<std::size_t>(1, c.sweep.values.size());
  for (std::size_t v = 0; v < n_values; ++v)
    cc.scenarios.push_back(ConfigScenario(src, c, root, n, i, v));
  cc.budget = ConfigBudget(c, root, n, cc.scenarios.front());
  return cc;
}

// The campaign's min_step yardstick (CampaignFaults::min_step) from the base scenario (its
// `set:` and the command line's overrides, no sweep value, no configuration): its IMU layout
// and per-sample noise. Sizes in min_step units need it for every channel drawn.
void SetYardstick(const CampaignSource& src, const input::Node& root, Campaign* c) {
  if (!root.Has("faults")) return;
  const input::Node again =
      scenarios::ParseDocument(src.text, src.file, scenarios::Document::Campaign);
  std::vector<input::Override> set = SetOverrides(again, c->scenario_set, src.file);
  set.push_back(input::ParseOverride("output.kml=false"));
  for (auto& o : scenarios::ParseOverrides(src.extra_set)) set.push_back(std::move(o));
  const flight::Scenario base = scenarios::LoadScenarioFileWithOverrides(src.scenario_path, set);
  MinStepYardstick& y = c->faults.min_step;
  if (base.imu) FillYardstick(*base.imu, &y);
  if (!c->faults.size_in_min_step) return;
  for (const sensors::SensorKind k : c->faults.channels) {
    if (y.Of(k).empty()) {
      root.Child("faults").Child("size").Fail(
          std::string("unit min_step needs white noise on the ") + sensors::ToString(k) +
          "s of the scenario (their noise sigma is 0: min_step is undefined)");
    }
  }
}

// The index of the configuration `fly` names (0 for `each`).
int FlyingConfiguration(const Campaign& c, const input::Node& root, const std::string& fly) {
  int index = c.fly_each ? 0 : -1;
  for (std::size_t i = 0; i < c.configs.size(); ++i) {
    if (c.configs[i].name == fly) {
      if (c.fly_each) root.Child("fly").Fail("'each' is ambiguous: a configuration has that name");
      index = static_cast<int>(i);
    }
  }
  if (index < 0) {
    root.Child("fly").Fail("must name one of the configurations or be 'each' ('" + fly +
                           "' is none)");
  }
  return index;
}

}  // namespace

Campaign ParseCampaign(const std::string& text, const std::string& file, long runs,
                       const std::vector<std::string>& extra_set) {
  const input::Node root = scenarios::ParseDocument(text, file, scenarios::Document::Campaign);
  Campaign c;
  c.document = input::YamlToJson(root.raw());
  c.file = file;
  c.name = root.String("name");
  if (const std::string rule = input::NameRule(c.name); !rule.empty())
    root.Child("name").Fail(rule);
  c.description = root.String("description");
  c.scenario = root.String("scenario");
  if (root.Has("set")) c.scenario_set = Strings(root, "set");
  // At most a million flights (at 10 flights/s, 28 hours on this machine's two cores; the
  // list of runs to do is made before the first one flies).
  constexpr long kMaxRuns = 1000000;
  c.runs = root.Integer("runs");
  if (runs > kMaxRuns)
    throw input::InputError("--runs", 0, "runs",
                            "must be in [1, 1000000], found " + std::to_string(runs));
  if (runs > 0) c.runs = runs;
  c.seed = static_cast<std::uint64_t>(root.Integer("seed"));
  if (auto f = root.OptionalChild("faults")) c.faults = ReadFaults(*f);
  if (auto d = root.OptionalChild("dispersions"))
    c.dispersion_sigma = scenarios::ReadDispersions(*d);
  if (auto sw = root.OptionalChild("sweep")) c.sweep = ReadSweep(*sw);
  c.sample_windows = ReadSampleWindows(root);
  c.mission = ReadMission(root);
  c.calibration = ReadCalibration(root);
  const std::string fly = root.String("fly");
  c.fly_each = fly == "each";

  const input::Node cfgs = root.Child("configurations");
  if (!cfgs.IsSequence() || cfgs.size() == 0)
    cfgs.Fail("must be a non-empty list of FDI configurations");
  const CampaignSource src{text, file, extra_set, ResolveScenario(file, c.scenario)};
  for (std::size_t i = 0; i < cfgs.size(); ++i)
    c.configs.push_back(ReadConfiguration(src, c, root, i));
  c.fly = FlyingConfiguration(c, root, fly);
  CheckCalibrationRuns(c, root);
  if (c.calibration.runs > 0 && !c.Calibrates())
    root.Child("calibration")
        .Fail("no configuration is calibrated (each has calibrate: false or no FDI)");
  SetYardstick(src, root, &c);
  root.Finish();
  return c;
}
nlohmann::json CampaignIdentity(const Campaign& c, const std::string& program) {
  nlohmann::json doc = c.document;
  doc.erase("runs");
  std::vector<std::string> set = c.scenario_set;
  set.push_back("output.kml=false");
  return {
      {"campaign", doc},
      {"scenario", scenarios::ResolvedScenarioDocument(ResolveScenario(c.file, c.scenario), set)},
      {"program", program}};
}

namespace {
std::string Short(const nlohmann::json& j) {
  if (j.is_null()) return "(absent)";
  std::string s = j.is_string() ? j.get<std::string>() : j.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

// A YAML scalar's number, when the whole text is one (0.01, 1.0e-2, 1e-2 and .01 are one).
std::optional<double> ScalarNumber(const std::string& s) {
  if (s.empty()) return std::nullopt;
  const char* b = s.data() + (s[0] == '+' ? 1 : 0);
  double v = 0.0;
  const auto r = std::from_chars(b, s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

// A YAML scalar's boolean (YAML 1.1 spellings, as yaml-cpp reads them).
std::optional<bool> ScalarBool(const std::string& s) {
  static const std::set<std::string> yes = {"true", "True", "TRUE", "yes", "Yes", "YES",
                                            "on",   "On",   "ON",   "y",   "Y"};
  static const std::set<std::string> no = {"false", "False", "FALSE", "no", "No", "NO",
                                           "off",   "Off",   "OFF",   "n",  "N"};
  if (yes.count(s)) return true;
  if (no.count(s)) return false;
  return std::nullopt;
}

// Two scalars (as YamlToJson writes them, strings) that say the same value: the same text,
// the same number or boolean however spelt, or two `key=value` overrides of one key whose
// values are the same.
bool SameScalar(const std::string& a, const std::string& b) {
  if (a == b) return true;
  if (const auto x = ScalarNumber(a), y = ScalarNumber(b); x && y) return *x == *y;
  if (const auto x = ScalarBool(a), y = ScalarBool(b); x && y) return *x == *y;
  const auto ea = a.find('='), eb = b.find('=');
  if (ea != std::string::npos && eb != std::string::npos && a.compare(0, ea, b, 0, eb) == 0)
    return SameScalar(a.substr(ea + 1), b.substr(eb + 1));
  return false;
}

void Diff(const nlohmann::json& a, const nlohmann::json& b, const std::string& path,
          std::vector<std::string>* out, std::size_t max) {
  if (out->size() >= max || a == b) return;
  if (a.is_string() && b.is_string() && SameScalar(a.get<std::string>(), b.get<std::string>()))
    return;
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
    for (std::size_t i = 0; i < a.size(); ++i)
      Diff(a[i], b[i], path + "[" + std::to_string(i) + "]", out, max);
    return;
  }
  out->push_back(path + ": " + Short(a) + " -> " + Short(b));
}
}  // namespace

std::vector<std::string> IdentityDifferences(const nlohmann::json& was, const nlohmann::json& now,
                                             std::size_t max) {
  std::vector<std::string> out;
  Diff(was, now, "", &out, max);
  return out;
}

}  // namespace rocketsim::montecarlo
