// Key declarations: for every key of a kind of input file its path, type, unit, default,
// allowed range or set, the groups of keys of which one must be given, the choice a key
// applies to, and a line saying what it is for. Node (yaml_reader.h) reads a document's keys
// through them; the reference page and the JSON Schema are generated from them. The tables
// of rocketsim's own files are in scenarios/schema*.cpp.
#pragma once

#include <deque>
#include <map>
#include <string>
#include <vector>

#include "input/yaml_reader.h"

namespace rocketsim::input {

enum class KeyType {
  Number,
  Integer,
  Boolean,
  String,
  Choice,       // a string from `choices`
  Numbers,      // a list of numbers
  Vector3,      // a list of 3 numbers
  Choices,      // a list of strings from `choices`, each at most once
  Strings,      // a list of strings
  Section,      // a map of keys (declared under its path)
  SectionList,  // a list of maps (their keys declared under path[])
  Other,        // a shape of its own, described by `type_text` and `json`
};

// Whether a key may be left out, and what its absence means.
enum class Presence {
  Required,  // must be given when its section is (and its condition holds)
  Default,   // absent means the declared default
  Derived,   // absent means a value computed from other keys (default_text says how)
  Optional,  // may be left out (a feature not used, or one of a group of alternatives)
};

// A key applies only when a key of the same map has one of some values (a phase's `type`).
struct Condition {
  std::string key;
  std::vector<std::string> values;
};

struct KeyDecl {
  std::string path;  // list elements as []: vehicle.stages[].engine.thrust_vac_N
  KeyType type = KeyType::Number;
  Presence presence = Presence::Optional;
  double default_number = 0.0;  // Number, Integer (Vector3: default_vector)
  double default_vector[3] = {0.0, 0.0, 0.0};
  std::string default_text;  // shown default; Boolean, String, Choice: the value itself
  Range range;               // Number, Integer; each entry of Numbers and Vector3
  std::string range_text;    // a range that depends on other values, as the reference says it
  std::vector<std::string> choices;   // Choice (and the entries of an Other list of choices)
  std::size_t min_items = 1;          // Numbers
  std::size_t max_items = 0;          // Numbers, Other lists (0: no limit)
  bool increasing = false;            // Numbers: strictly increasing breakpoints
  std::vector<Condition> conditions;  // all must hold for the key to apply
  std::string unit;                   // from the suffix rule unless declared
  std::string type_text;              // Other: the type as the reference shows it
  std::string json;                   // Other: its JSON Schema (a JSON object's text)
  bool open = false;  // Section, SectionList: keys of its own besides the declared ones
  std::string rule;   // a further rule the loader checks, in words
  std::string description;

  // Fluent setters for the tables.
  KeyDecl& Num(Range r = Range::Any());
  KeyDecl& Int(Range r = Range::Any());
  KeyDecl& Bool();
  KeyDecl& Str();
  KeyDecl& OneOfValues(std::vector<std::string> allowed);  // a choice
  KeyDecl& List(Range r = Range::Any(), std::size_t min_items = 1, bool increasing = false);
  KeyDecl& Vec3(Range r = Range::Any());
  KeyDecl& ChoiceList(std::vector<std::string> allowed);
  KeyDecl& StrList();
  KeyDecl& Map();
  KeyDecl& Maps();
  KeyDecl& Shape(std::string type_text, std::string json);
  KeyDecl& Required();
  KeyDecl& Def(double v, std::string shown = "");  // Number, Integer
  KeyDecl& DefStr(const char* v);                  // Boolean ("true"/"false"), String, Choice
  KeyDecl& DefVec(double x, double y, double z);
  KeyDecl& Derived(std::string how);
  KeyDecl& Optional();
  KeyDecl& If(std::string key, std::vector<std::string> values);
  KeyDecl& RangeFrom(std::string text);  // the range depends on other values
  KeyDecl& Unit(std::string u);
  KeyDecl& Rule(std::string text);
  KeyDecl& Open();
  KeyDecl& Doc(std::string text);
};

// Keys of one map of which exactly one (or at most one) alternative must be given; an
// alternative is one key or several given together.
struct KeyGroup {
  std::string section;  // the map's path ("" for the top level)
  std::vector<std::vector<std::string>> alternatives;
  bool exactly = true;                // false: at most one
  std::vector<Condition> conditions;  // as KeyDecl's
  std::string Describe() const;       // "exactly one of a, b" / "a + b or c + d"
};

class Schema {
 public:
  // The declaration of a path (list elements as []), or nullptr.
  const KeyDecl* Find(const std::string& path) const;
  KeyDecl* Find(const std::string& path);
  // Every key, in declaration order.
  const std::deque<KeyDecl>& keys() const { return keys_; }
  const std::vector<KeyGroup>& groups() const { return groups_; }
  // The keys directly in the map at `section` ("" for the top level), in declaration order.
  std::vector<const KeyDecl*> KeysOf(const std::string& section) const;

  KeyDecl& Add(const std::string& path);
  void AddGroup(KeyGroup g) { groups_.push_back(std::move(g)); }
  // Copies the keys and groups at and below `section` of another schema.
  void CopyFrom(const Schema& other, const std::string& section);
  void Remove(const std::string& path);

 private:
  std::deque<KeyDecl> keys_;
  std::map<std::string, std::size_t> index_;
  std::vector<KeyGroup> groups_;
};

// Declares keys under a prefix ("vehicle.stages[]"), for the tables.
class SchemaTable {
 public:
  SchemaTable(Schema* s, std::string prefix) : schema_(s), prefix_(std::move(prefix)) {}
  KeyDecl& Key(const std::string& name) const { return schema_->Add(Path(name)); }
  SchemaTable In(const std::string& name) const { return {schema_, Path(name)}; }
  void ExactlyOne(std::vector<std::vector<std::string>> alternatives,
                  std::vector<Condition> conditions = {}) const;
  void AtMostOne(std::vector<std::vector<std::string>> alternatives) const;
  const std::string& prefix() const { return prefix_; }

 private:
  std::string Path(const std::string& name) const {
    return prefix_.empty() ? name : prefix_ + "." + name;
  }
  Schema* schema_;
  std::string prefix_;
};

// The unit a key's suffix names ("_deg_h" -> "deg/h", "_m_s2_per_s" -> "m/s^2/s", ...), or "".
std::string UnitOfKey(const std::string& key);

// A path with list indices replaced by [] ("a.b[3].c" -> "a.b[].c").
std::string SchemaPathOf(const std::string& path);

// The shown form of a declared default ("required", "optional", the value, "derived: how").
std::string DefaultText(const KeyDecl& k);
// The type as the reference shows it ("number", "one of: a, b", "list of numbers", ...).
std::string TypeText(const KeyDecl& k);
// The range rule as the loader words it ("must be in [0, 1]"), or "".
std::string RangeText(const KeyDecl& k);
// "only with type: kick" (or "" when there are no conditions).
std::string ConditionText(const std::vector<Condition>& conditions);

}  // namespace rocketsim::input
