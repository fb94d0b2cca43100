#include "scenarios/schema.h"

namespace rocketsim::scenarios {

namespace {

// An FDI replay configuration: the recorded data's form and the scenario's imu and fdi
// sections (no lever arm, no imu.csv; the sample rate is the data's own).
void DeclareReplay(Schema* s, const Schema& scenario) {
  const input::SchemaTable t(s, "");
  t.Key("name")
      .Str()
      .Derived("the file's name without .yaml")
      .Doc("names the replay in its outputs");
  t.Key("description").Str().DefStr("").Doc("free text, copied into the outputs");
  t.Key("samples")
      .OneOfValues({"rate", "increment"})
      .DefStr("rate")
      .Doc(
          "rate: the columns are rates (rad/s, m/s^2); increment: increments per sample (rad, "
          "m/s)");
  s->CopyFrom(scenario, "imu");
  s->CopyFrom(scenario, "fdi");
  s->Remove("imu.position_m");
  s->Remove("imu.csv");
  for (const char* k : {"imu", "fdi"}) s->Find(k)->Required();
  s->Find("imu.rate_hz")->Required().Doc("the recorded data's sample rate");
}

Schema Build(Document d) {
  Schema s;
  if (d == Document::Campaign) {
    DeclareCampaign(&s);
    return s;
  }
  Schema scenario;
  DeclareTopLevel(&scenario);
  DeclareEnvironment(&scenario);
  DeclareVehicle(&scenario);
  DeclareGuidance(&scenario);
  DeclareImu(&scenario);
  DeclareOnboard(&scenario);
  DeclareFdi(&scenario);
  if (d == Document::Scenario) return scenario;
  DeclareReplay(&s, scenario);
  return s;
}

}  // namespace

const Schema& DocumentSchema(Document d) {
  static const Schema scenario = Build(Document::Scenario);
  static const Schema campaign = Build(Document::Campaign);
  static const Schema replay = Build(Document::Replay);
  return d == Document::Scenario ? scenario : d == Document::Campaign ? campaign : replay;
}

input::Node ParseDocument(const std::string& text, const std::string& file, Document d,
                          const std::string& schema_path) {
  return input::Node::Parse(text, file, DocumentSchema(d), schema_path);
}

}  // namespace rocketsim::scenarios
