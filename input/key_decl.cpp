// The declaration types and lookup (schema.h), the units of the key suffixes, and the schemas
// of the three kinds of input file assembled from the section tables.
#include "input/key_decl.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rocketsim::input {

KeyDecl& KeyDecl::Num(Range r) {
  type = KeyType::Number;
  range = r;
  return *this;
}
KeyDecl& KeyDecl::Int(Range r) {
  type = KeyType::Integer;
  range = r;
  return *this;
}
KeyDecl& KeyDecl::Bool() {
  type = KeyType::Boolean;
  return *this;
}
KeyDecl& KeyDecl::Str() {
  type = KeyType::String;
  return *this;
}
KeyDecl& KeyDecl::OneOfValues(std::vector<std::string> allowed) {
  type = KeyType::Choice;
  choices = std::move(allowed);
  return *this;
}
KeyDecl& KeyDecl::List(Range r, std::size_t min, bool increasing_values) {
  type = KeyType::Numbers;
  range = r;
  min_items = min;
  increasing = increasing_values;
  return *this;
}
KeyDecl& KeyDecl::Vec3(Range r) {
  type = KeyType::Vector3;
  range = r;
  return *this;
}
KeyDecl& KeyDecl::ChoiceList(std::vector<std::string> allowed) {
  type = KeyType::Choices;
  choices = std::move(allowed);
  return *this;
}
KeyDecl& KeyDecl::StrList() {
  type = KeyType::Strings;
  return *this;
}
KeyDecl& KeyDecl::Map() {
  type = KeyType::Section;
  return *this;
}
KeyDecl& KeyDecl::Maps() {
  type = KeyType::SectionList;
  return *this;
}
KeyDecl& KeyDecl::Shape(std::string text, std::string schema_json) {
  type = KeyType::Other;
  type_text = std::move(text);
  json = std::move(schema_json);
  return *this;
}
KeyDecl& KeyDecl::Required() {
  presence = Presence::Required;
  return *this;
}
KeyDecl& KeyDecl::Def(double v, std::string shown) {
  presence = Presence::Default;
  default_number = v;
  default_text = shown.empty() ? FormatNumber(v) : std::move(shown);
  return *this;
}
KeyDecl& KeyDecl::DefStr(const char* v) {
  presence = Presence::Default;
  default_text = v;
  return *this;
}
KeyDecl& KeyDecl::DefVec(double x, double y, double z) {
  presence = Presence::Default;
  default_vector[0] = x;
  default_vector[1] = y;
  default_vector[2] = z;
  default_text = "[" + FormatNumber(x) + ", " + FormatNumber(y) + ", " + FormatNumber(z) + "]";
  return *this;
}
KeyDecl& KeyDecl::Derived(std::string how) {
  presence = Presence::Derived;
  default_text = std::move(how);
  return *this;
}
KeyDecl& KeyDecl::Optional() {
  presence = Presence::Optional;
  return *this;
}
KeyDecl& KeyDecl::If(std::string key, std::vector<std::string> values) {
  conditions.push_back({std::move(key), std::move(values)});
  return *this;
}
KeyDecl& KeyDecl::RangeFrom(std::string text) {
  range_text = std::move(text);
  return *this;
}
KeyDecl& KeyDecl::Unit(std::string u) {
  unit = std::move(u);
  return *this;
}
KeyDecl& KeyDecl::Rule(std::string text) {
  rule = std::move(text);
  return *this;
}
KeyDecl& KeyDecl::Open() {
  open = true;
  return *this;
}
KeyDecl& KeyDecl::Doc(std::string text) {
  description = std::move(text);
  return *this;
}

std::string KeyGroup::Describe() const {
  std::string out = exactly ? "exactly one of " : "at most one of ";
  for (std::size_t i = 0; i < alternatives.size(); ++i) {
    std::string alt;
    for (const auto& k : alternatives[i]) alt += (alt.empty() ? "" : " + ") + k;
    out += (i == 0 ? "" : i + 1 == alternatives.size() ? " or " : ", ") + alt;
  }
  return out;
}

const KeyDecl* Schema::Find(const std::string& path) const {
  const auto it = index_.find(path);
  return it == index_.end() ? nullptr : &keys_[it->second];
}

KeyDecl* Schema::Find(const std::string& path) {
  const auto it = index_.find(path);
  return it == index_.end() ? nullptr : &keys_[it->second];
}

KeyDecl& Schema::Add(const std::string& path) {
  if (index_.count(path) > 0) throw std::logic_error("key '" + path + "' is declared twice");
  index_[path] = keys_.size();
  keys_.emplace_back();
  keys_.back().path = path;
  keys_.back().unit = UnitOfKey(path);
  return keys_.back();
}

std::vector<const KeyDecl*> Schema::KeysOf(const std::string& section) const {
  std::vector<const KeyDecl*> out;
  const std::string prefix = section.empty() ? "" : section + ".";
  for (const auto& k : keys_) {
    if (k.path.size() <= prefix.size() || k.path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = k.path.substr(prefix.size());
    if (rest.find_first_of(".[") == std::string::npos) out.push_back(&k);
  }
  return out;
}

namespace {
bool AtOrBelow(const std::string& path, const std::string& section) {
  return path == section ||
         (path.size() > section.size() && path.compare(0, section.size(), section) == 0 &&
          (path[section.size()] == '.' || path[section.size()] == '['));
}
}  // namespace

void Schema::CopyFrom(const Schema& other, const std::string& section) {
  for (const auto& k : other.keys_) {
    if (AtOrBelow(k.path, section)) Add(k.path) = k;
  }
  for (const auto& g : other.groups_) {
    if (AtOrBelow(g.section, section)) groups_.push_back(g);
  }
}

void Schema::Remove(const std::string& path) {
  std::deque<KeyDecl> kept;
  for (auto& k : keys_) {
    if (k.path != path) kept.push_back(std::move(k));
  }
  keys_ = std::move(kept);
  index_.clear();
  for (std::size_t i = 0; i < keys_.size(); ++i) index_[keys_[i].path] = i;
}

void SchemaTable::ExactlyOne(std::vector<std::vector<std::string>> alternatives,
                             std::vector<Condition> conditions) const {
  schema_->AddGroup({prefix_, std::move(alternatives), true, std::move(conditions)});
}

void SchemaTable::AtMostOne(std::vector<std::vector<std::string>> alternatives) const {
  schema_->AddGroup({prefix_, std::move(alternatives), false, {}});
}

std::string UnitOfKey(const std::string& key) {
  // Longest suffix first.
  static const std::vector<std::pair<std::string, std::string>> kUnits = {
      {"_ppm_per_deg_s", "ppm/(deg/s)"},
      {"_deg_h_per_g", "deg/h/g"},
      {"_deg_h_per_K", "deg/h/K"},
      {"_ppm_per_g", "ppm/g"},
      {"_g_per_K", "g/K"},
      {"_m_s2_per_s", "m/s^2/s"},
      {"_deg_h_per_s", "deg/h/s"},
      {"_m_s_sqrt_h", "m/s/sqrt(h)"},
      {"_deg_sqrt_h", "deg/sqrt(h)"},
      {"_mg_per_s", "mg/s"},
      {"_rad2_s2", "rad^2/s^2"},
      {"_m2_s4", "m^2/s^4"},
      {"_kg_m2", "kg m^2"},
      {"_m3_s2", "m^3/s^2"},
      {"_arcsec", "arcsec"},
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
      {"_K", "K"},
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

std::string SchemaPathOf(const std::string& path) {
  std::string out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i] == '[') {
      const auto close = path.find(']', i);
      out += "[]";
      i = close == std::string::npos ? path.size() : close;
    } else {
      out += path[i];
    }
  }
  return out;
}

std::string DefaultText(const KeyDecl& k) {
  switch (k.presence) {
    case Presence::Required:
      return k.conditions.empty() ? "required" : "required (where it applies)";
    case Presence::Default:
      return k.default_text.empty() ? "\"\"" : k.default_text;
    case Presence::Derived:
      return "derived: " + k.default_text;
    case Presence::Optional:
      break;
  }
  return "optional";
}

std::string TypeText(const KeyDecl& k) {
  switch (k.type) {
    case KeyType::Number:
      return "number";
    case KeyType::Integer:
      return "integer";
    case KeyType::Boolean:
      return "boolean";
    case KeyType::String:
      return "string";
    case KeyType::Choice:
      return "one of: " + Join(k.choices);
    case KeyType::Numbers:
      return std::string("list of numbers") + (k.increasing ? ", strictly increasing" : "") +
             (k.min_items > 1 ? " (at least " + std::to_string(k.min_items) + ")" : "");
    case KeyType::Vector3:
      return "list of 3 numbers";
    case KeyType::Choices:
      return "list of: " + Join(k.choices);
    case KeyType::Strings:
      return "list of strings";
    case KeyType::Section:
      return "section";
    case KeyType::SectionList:
      return "list of sections";
    case KeyType::Other:
      return k.type_text;
  }
  return "";
}

std::string RangeText(const KeyDecl& k) {
  std::string r = k.range_text;
  if (r.empty() && (k.type == KeyType::Number || k.type == KeyType::Integer ||
                    k.type == KeyType::Numbers || k.type == KeyType::Vector3)) {
    r = k.range.Describe();
    if (r == "must be a finite number") r.clear();
  }
  if (!r.empty() && (k.type == KeyType::Numbers || k.type == KeyType::Vector3) &&
      r.rfind("each", 0) != 0)
    r = "each " + r;
  return r;
}

std::string ConditionText(const std::vector<Condition>& conditions) {
  std::string out;
  for (const auto& c : conditions) {
    out += (out.empty() ? "only with " : " and ") + c.key + ": ";
    for (std::size_t i = 0; i < c.values.size(); ++i) out += (i ? " or " : "") + c.values[i];
  }
  return out;
}

}  // namespace rocketsim::input
