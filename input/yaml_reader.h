// Strict, line-aware reading of YAML input files (scenarios, campaigns, replay configurations)
// into plain values.
//
// Every read names its key (declared in key_decl.h); a missing required key, a value of the wrong
// type, a value out of range, a non-finite number, non-increasing breakpoints, or a key that nobody
// read (an unknown key: call Finish() on every map once it has been read) raises InputError whose
// message names the file, the line, the full key path and the rule broken. Nothing below
// the loaders sees YAML: they turn these values into the modules' parameter structs.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace rocketsim::input {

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

// A number as messages show it (10 significant digits, shortest form).
std::string FormatNumber(double v);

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
  bool operator==(const Range&) const = default;
};

// Where a value set over a document came from, for messages that name the place the user
// wrote it: `--set` on the command line (line 0), or a key of another file (a campaign
// configuration's key, with its line there).
struct OverrideSource {
  std::string file = "--set";
  int line = 0;     // 0: none
  std::string key;  // the key as written there ("configurations[1].pfa"); for --set the path
};
// One value set over a document at a key path ("fdi.gyro.pfa", "guidance.phases[1].end_s").
struct Override {
  std::string path;
  YAML::Node value;  // with its marks when it comes from a file
  OverrideSource source;
};

class Schema;
struct KeyDecl;

// A map, list or value of a document. Its keys are read through their declarations
// (schema.h): the accessors take a key's range, default and choices from the declaration of
// its path, and reading a key that is not declared throws std::logic_error naming the path (a
// loader bug, not an input error).
class Node {
 public:
  // Parses a whole document. `file` is used in messages. Throws InputError on a syntax error.
  // `schema_path` is the declared path of the document's root ("" for a whole file;
  // "imu.faults[]" for one fault given on its own).
  static Node Parse(const std::string& text, const std::string& file, const Schema& schema,
                    const std::string& schema_path = "");

  Node(YAML::Node node, std::string file, std::string path, const Schema& schema);

  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  int line() const;
  bool IsMap() const { return node_.IsMap(); }
  bool IsSequence() const { return node_.IsSequence(); }
  bool IsScalar() const { return node_.IsScalar(); }
  std::size_t size() const { return node_.size(); }
  const YAML::Node& raw() const { return node_; }

  [[noreturn]] void Fail(const std::string& rule) const;
  // The overrides applied to this node's document, latest last: an error in a value one of
  // them set (or in a map it changed) names the override's file, line and key, not the
  // document's. Children read afterwards inherit them.
  void SetOverrides(std::vector<Override> overrides);

  // The declaration of a key of this map (std::logic_error when there is none).
  const KeyDecl& Declaration(const std::string& key) const;

  // Map access (this node must be a map). A key that is absent takes its declared default;
  // one without a default is a missing required key (InputError).
  bool Has(const std::string& key) const;
  Node Child(const std::string& key) const;  // required
  std::optional<Node> OptionalChild(const std::string& key) const;
  double Number(const std::string& key) const;
  int Integer(const std::string& key) const;
  bool Bool(const std::string& key) const;
  // Scalar text; must be valid UTF-8 (it reaches JSON and KML outputs).
  std::string String(const std::string& key) const;
  std::string Choice(const std::string& key) const;
  Eigen::Vector3d Vector3(const std::string& key) const;
  std::vector<double> Numbers(const std::string& key) const;

  // Where the rule depends on other values (a sensor number up to the layout's count), or the
  // loader checks it itself (in SI, across alternative units): the caller's range, for a key
  // whose declaration says so (or whose declared range it equals).
  double Number(const std::string& key, Range r) const;
  int Integer(const std::string& key, Range r) const;
  std::vector<double> Numbers(const std::string& key, Range r) const;
  // Defaults derived from other values (declared Derived), or equal to the declared default.
  double NumberOr(const std::string& key, double fallback) const;
  std::string StringOr(const std::string& key, const std::string& fallback) const;
  Eigen::Vector3d Vector3Or(const std::string& key, const Eigen::Vector3d& fallback) const;
  // As Bool and Choice, with the default and choices given again (they must match the
  // declaration).
  bool BoolOr(const std::string& key, bool fallback) const;
  std::string ChoiceOr(const std::string& key, const std::string& fallback,
                       const std::vector<std::string>& allowed) const;

  // For keys read in a way of the caller's own (one of several alternatives, say): checks the
  // declaration and accepts the key in this map.
  void Declare(const std::string& key) const;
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
    std::set<std::string> keys;   // present and read
    std::set<std::string> valid;  // asked for (present or not): the keys this map accepts
  };
  Node(YAML::Node node, std::string file, std::string path, const Schema* schema,
       std::string schema_path);
  struct Place {
    std::string file;
    int line = 0;
    std::string key;
  };
  // Where an error at key_path is reported: `mark` is the mark of the node the error is
  // about (own_mark) or of its parent map (a missing key).
  Place Locate(const std::string& key_path, const YAML::Mark& mark, bool own_mark) const;
  Node Sub(YAML::Node n, std::string path, std::string schema_path) const;
  std::string KeyPath(const std::string& key) const;
  Node RequireChild(const std::string& key) const;
  bool Present(const std::string& key) const;
  // The declaration of `key`, which must be of one of these types.
  const KeyDecl& Expect(const std::string& key, std::initializer_list<int> types) const;
  double ReadNumber(const std::string& key, const KeyDecl& d, const Range& r) const;
  int ReadInteger(const std::string& key, const KeyDecl& d, const Range& r) const;
  std::vector<double> ReadNumbers(const std::string& key, const KeyDecl& d, const Range& r) const;
  static const KeyDecl& CheckRange(const KeyDecl& d, const Range& r);

  YAML::Node node_;
  std::string file_;
  std::string path_;
  const Schema* schema_;
  std::string schema_path_;
  std::shared_ptr<Used> used_;
  std::shared_ptr<const std::vector<Override>> overrides_;
};

// Levenshtein distance (insertions, deletions, substitutions), for "did you mean" hints.
std::size_t EditDistance(const std::string& a, const std::string& b);

// One "--set key.path=value" assignment as an override: the path uses '.' between map keys
// and [i] for sequence elements; the value is parsed as YAML. Throws InputError (file "--set")
// when the assignment is malformed.
Override ParseOverride(const std::string& assignment);
// Applies an override to a document. Intermediate maps are created when missing (so that
// validation then reports an unknown key). Throws InputError (at the override's source) when
// the path is malformed or runs through a scalar or past the end of a list.
void ApplyOverride(YAML::Node& root, const Override& o);
// ApplyOverride(root, ParseOverride(assignment)).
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

}  // namespace rocketsim::input
