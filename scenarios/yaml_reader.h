// Strict, line-aware reading of YAML scenario files into plain values.
//
// Every read names its key; a missing required key, a value of the wrong type, a value out of
// range, a non-finite number, non-increasing breakpoints, or a key that nobody read (an
// unknown key: call Finish() on every map once it has been read) raises InputError whose
// message names the file, the line, the full key path and the rule broken. Nothing below
// scenarios/ sees YAML: the loader turns these values into the modules' parameter structs.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace rocketsim::scenarios {

class InputError : public std::runtime_error {
 public:
  // "FILE:LINE: key 'KEY': RULE"; key_kind names what KEY is ("column" for a data file's).
  InputError(const std::string& file, int line, const std::string& key, const std::string& rule,
             const std::string& key_kind = "key");
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& rule() const { return rule_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string rule_;
};

// Inclusive/exclusive numeric range with a readable description.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  static Range Any() { return {}; }
  static Range Positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range NonNegative() {
    return {0.0, std::numeric_limits<double>::infinity(), false, false};
  }
  static Range Closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range Open(double lo, double hi) { return {lo, hi, true, true}; }
  static Range OpenClosed(double lo, double hi) { return {lo, hi, true, false}; }  // (lo, hi]
  bool Contains(double v) const;
  std::string Describe() const;
};

class Node {
 public:
  // Parses a whole document. `file` is used in messages. Throws InputError on a syntax error.
  static Node Parse(const std::string& text, const std::string& file);

  Node(YAML::Node node, std::string file, std::string path);

  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  int line() const;
  bool IsMap() const { return node_.IsMap(); }
  bool IsSequence() const { return node_.IsSequence(); }
  bool IsScalar() const { return node_.IsScalar(); }
  std::size_t size() const { return node_.size(); }
  const YAML::Node& raw() const { return node_; }

  [[noreturn]] void Fail(const std::string& rule) const;

  // Map access (this node must be a map).
  bool Has(const std::string& key) const;
  Node Child(const std::string& key) const;  // required
  std::optional<Node> OptionalChild(const std::string& key) const;
  double Number(const std::string& key, Range r = Range::Any()) const;
  double NumberOr(const std::string& key, double fallback, Range r = Range::Any()) const;
  int Integer(const std::string& key, Range r = Range::Any()) const;
  int IntegerOr(const std::string& key, int fallback, Range r = Range::Any()) const;
  bool Bool(const std::string& key) const;
  bool BoolOr(const std::string& key, bool fallback) const;
  // Scalar text; must be valid UTF-8 (it reaches JSON and KML outputs).
  std::string String(const std::string& key) const;
  std::string StringOr(const std::string& key, const std::string& fallback) const;
  std::string Choice(const std::string& key, const std::vector<std::string>& allowed) const;
  std::string ChoiceOr(const std::string& key, const std::string& fallback,
                       const std::vector<std::string>& allowed) const;
  Eigen::Vector3d Vector3(const std::string& key, Range r = Range::Any()) const;
  Eigen::Vector3d Vector3Or(const std::string& key, const Eigen::Vector3d& fallback,
                            Range r = Range::Any()) const;
  // A list of numbers; min_size >= 1; `increasing` requires strictly increasing values.
  std::vector<double> Numbers(const std::string& key, std::size_t min_size = 1,
                              bool increasing = false, Range r = Range::Any()) const;
  // For keys read in a way of the caller's own (one of several alternatives, say): records
  // an optional key for the key reference (KeyRecorder) and accepts it in this map.
  void Declare(const std::string& key, const std::string& type, const std::string& rule) const;
  // Every key of this map must have been read; otherwise: unknown key (with the list of
  // keys this map accepts).
  void Finish() const;

  // Sequence access (this node must be a sequence).
  Node Element(std::size_t i) const;
  double AsNumber(Range r = Range::Any()) const;
  std::string AsString() const;  // a UTF-8 scalar
  std::vector<double> AsNumbers(std::size_t min_size = 1, bool increasing = false,
                                Range r = Range::Any()) const;

 private:
  struct Used {
    std::set<std::string> keys;    // present and read
    std::set<std::string> valid;   // asked for (present or not): the keys this map accepts
    std::set<std::string> probed;  // asked for through Has() (so not required)
  };
  std::string KeyPath(const std::string& key) const;
  Node RequireChild(const std::string& key) const;
  bool Present(const std::string& key) const;  // Has() without marking the key optional
  void Record(const std::string& key, const std::string& type, const std::string& fallback,
              const std::string& rule, bool optional) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::shared_ptr<Used> used_;
};

// The loader's key table, as the loader itself reads it: while a KeyRecorder is alive on a
// thread, every key read through Node on that thread is recorded with its type, default and
// rule (docs/scenario_reference.md is generated from it: `rocketsim reference`).
struct KeyRecord {
  std::string path;  // list indices as [i]: guidance.phases[i].angle_deg
  std::string type;  // number, integer, boolean, string, one of ..., list of numbers, section, list
  std::string fallback;  // the default when optional ("" if none or required; kVaries when
                         // it differs between places or loads: derived from other keys)
  static constexpr const char* kVaries = "\x01varies";
  std::string rule;  // "must be in [0, 1]", ...
  bool optional = true;
};
class KeyRecorder {
 public:
  KeyRecorder();
  ~KeyRecorder();
  KeyRecorder(const KeyRecorder&) = delete;
  KeyRecorder& operator=(const KeyRecorder&) = delete;
  // By path, in the order first read.
  const std::vector<KeyRecord>& records() const { return records_; }
  void Add(KeyRecord r);

 private:
  std::vector<KeyRecord> records_;
  KeyRecorder* previous_;
};

// Levenshtein distance (insertions, deletions, substitutions), for "did you mean" hints.
std::size_t EditDistance(const std::string& a, const std::string& b);

// Applies one "--set key.path=value" override to a document: the path uses '.' between map
// keys and [i] for sequence elements; the value is parsed as YAML. Intermediate maps are
// created when missing (so that validation then reports an unknown key). Throws InputError
// (file "--set") when the assignment is malformed or the path runs through a scalar.
void ApplyOverride(YAML::Node& root, const std::string& assignment);

// A deep copy without source marks (errors in it are reported without a line).
YAML::Node WithoutMarks(const YAML::Node& n);
// Merges `over` into `base` in place: maps merge key by key (recursively); any other value
// (scalar or list) in `over` replaces the base's.
void DeepMerge(YAML::Node& base, const YAML::Node& over);

// "a, b, c" (lists of valid names in messages).
std::string Join(const std::vector<std::string>& v);

// UTF-8 validity (no overlong forms, surrogates or values beyond U+10FFFF).
bool IsValidUtf8(const std::string& s);

// Why a scenario or campaign name cannot name its output directory runs/<name>/ (path
// separators, '.', '..', control characters); empty when it can.
std::string NameRule(const std::string& name);

// A YAML document as JSON (scalars as strings, maps with sorted keys): a canonical form in
// which two documents that say the same compare equal.
nlohmann::json YamlToJson(const YAML::Node& n);

}  // namespace rocketsim::scenarios
