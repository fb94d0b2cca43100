#include "replay/config.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "input/yaml_reader.h"
#include "scenarios/schema.h"
#include "scenarios/section_readers.h"

namespace rocketsim::replay {

using input::InputError;
using input::Node;
using input::Range;

namespace {

// A regressor other than ls needs what only a flight has.
std::string RegressorRule(fdi::ChannelConfig::RegressorSource r, bool gyro) {
  using Source = fdi::ChannelConfig::RegressorSource;
  const std::string what = gyro ? "angular rate" : "specific force";
  if (r == Source::Truth) {
    return "'truth' needs a flight (the true " + what +
           "); recorded data has only the sensor outputs: use ls";
  }
  if (r == Source::Model) {
    return "'model' needs a flight (the onboard dynamics model's predicted " + what +
           "); recorded data has only the sensor outputs: use ls";
  }
  return "";
}

// The line of a key path (a.b.c) in the document, 0 when it is not there (inherited through
// base:, or given with --set).
int LineOf(const YAML::Node& root, const std::vector<std::string>& path) {
  YAML::Node n;
  n.reset(root);  // (assigning a YAML::Node would write into the document)
  for (const auto& k : path) {
    if (!n.IsMap()) return 0;
    const YAML::Node& parent = n;
    const YAML::Node child = parent[k];
    if (!child) return 0;
    n.reset(child);
  }
  return n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void RefuseFlightRegressors(ReplayConfig* c, const YAML::Node& root) {
  for (const bool gyro : {true, false}) {
    const auto& spec = gyro ? c->gyro : c->accel;
    if (!spec.enabled) continue;
    const std::string rule = RegressorRule(spec.config.regressor, gyro);
    const std::string ch = gyro ? "gyro" : "accel";
    if (!rule.empty())
      throw InputError(c->file, LineOf(root, {"fdi", ch, "regressor"}), "fdi." + ch + ".regressor",
                       rule);
  }
  if (!c->gyro.enabled && !c->accel.enabled) {
    throw InputError(c->file, LineOf(root, {"fdi"}), "fdi",
                     "no FDI channel is enabled: nothing to replay");
  }
}

ReplayConfig FromScenario(const std::string& path_or_name,
                          const std::vector<std::string>& overrides, const YAML::Node& own_root) {
  const flight::Scenario s = scenarios::LoadScenarioFile(path_or_name, overrides);
  ReplayConfig c;
  c.name = s.name;
  c.file = s.source;
  c.resolved_json = s.resolved_json;
  c.from_scenario = true;
  if (!s.imu)
    throw InputError(c.file, 0, "imu",
                     "the scenario has no imu section: there is no sensor to replay");
  c.imu = *s.imu;
  c.gyro = s.fdi_gyro;
  c.accel = s.fdi_accel;
  c.fdi_csv = s.fdi_csv;
  RefuseFlightRegressors(&c, own_root);
  return c;
}

ReplayConfig FromReplayFile(const std::string& text, const std::string& file,
                            const std::vector<std::string>& overrides) {
  Node root = scenarios::ParseDocument(text, file, scenarios::Document::Replay);
  if (!root.IsMap()) root.Fail("must be a map with the keys name, samples, imu and fdi");
  YAML::Node doc = root.raw();
  if (!overrides.empty()) {
    doc = YAML::Clone(root.raw());
    for (const auto& o : overrides) input::ApplyOverride(doc, o);
    root = Node(doc, file, "", scenarios::DocumentSchema(scenarios::Document::Replay));
  }
  ReplayConfig c;
  c.file = file;
  c.resolved_json =
      input::YamlToJson(doc).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  c.name = root.StringOr("name", std::filesystem::path(file).stem().string());
  if (const std::string rule = input::NameRule(c.name); !rule.empty())
    root.Child("name").Fail(rule);
  (void)root.StringOr("description", "");
  c.samples = root.ChoiceOr("samples", "rate", {"rate", "increment"}) == "rate"
                  ? SampleForm::Rate
                  : SampleForm::Increment;
  const Node imu = root.Child("imu");
  // The data's own rate: no flight supplies a tick rate to default to.
  const double rate = imu.Number("rate_hz", Range::OpenClosed(0.0, 1e5));
  bool csv = false;
  c.imu = scenarios::ReadImu(imu, rate, &csv, scenarios::ImuSectionUse::Replay);
  const Node f = root.Child("fdi");
  const bool fdi_on = f.BoolOr("enabled", true);
  c.gyro.enabled = c.accel.enabled = false;
  if (auto g = f.OptionalChild("gyro")) c.gyro = scenarios::ReadFdiChannel(*g, c.imu, true, rate);
  if (auto a = f.OptionalChild("accel"))
    c.accel = scenarios::ReadFdiChannel(*a, c.imu, false, rate);
  c.fdi_csv = f.BoolOr("csv", true);
  if (!fdi_on) c.gyro.enabled = c.accel.enabled = false;
  f.Finish();
  root.Finish();
  RefuseFlightRegressors(&c, doc);
  return c;
}

}  // namespace

std::string SensorColumn(sensors::SensorKind kind, int i, SampleForm form) {
  const bool gyro = kind == sensors::SensorKind::Gyro;
  const std::string unit =
      form == SampleForm::Rate ? (gyro ? "_rad_s" : "_m_s2") : (gyro ? "_rad" : "_m_s");
  return std::string(sensors::ToString(kind)) + "_" + std::to_string(i) + unit;
}

std::string FaultColumn(sensors::SensorKind kind, int i) {
  return std::string(sensors::ToString(kind)) + "_" + std::to_string(i) + "_fault";
}

ReplayConfig LoadReplayConfig(const std::string& path_or_name,
                              const std::vector<std::string>& overrides) {
  if (!std::filesystem::is_regular_file(path_or_name)) {
    // Not a file: a shipped scenario's name (LoadScenarioFile lists them when it is none).
    return FromScenario(path_or_name, overrides, YAML::Node());
  }
  const std::string text = ReadText(path_or_name);
  const Node root = scenarios::ParseDocument(text, path_or_name);
  if (root.IsMap() && (root.raw()["vehicle"] || root.raw()["base"])) {
    return FromScenario(path_or_name, overrides, root.raw());
  }
  return FromReplayFile(text, path_or_name, overrides);
}

}  // namespace rocketsim::replay
