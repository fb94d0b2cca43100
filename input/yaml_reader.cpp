#include "input/yaml_reader.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "input/key_decl.h"

namespace rocketsim::input {

namespace {
std::string ScalarText(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}
}  // namespace

InputError::InputError(const std::string& file, int line, const std::string& key,
                       const std::string& rule, const std::string& key_kind)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                         (key.empty() ? std::string("document") : key_kind + " '" + key + "'") +
                         ": " + rule),
      file_(file),
      line_(line),
      key_(key),
      rule_(rule) {}

std::string FormatNumber(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

bool Range::Contains(double v) const {
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::Describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    return std::string("must be in ") + (lo_open ? "(" : "[") + FormatNumber(lo) + ", " +
           FormatNumber(hi) + (hi_open ? ")" : "]");
  }
  if (has_lo) return std::string("must be ") + (lo_open ? "> " : ">= ") + FormatNumber(lo);
  if (has_hi) return std::string("must be ") + (hi_open ? "< " : "<= ") + FormatNumber(hi);
  return "must be a finite number";
}

namespace {
// Aliases make a document a graph: a self-referential one (`a: &a [*a]`) is infinitely
// deep, and a few of them referring to each other ("billion laughs") expand to billions of
// values. Every traversal after this one expands aliases, so the document is first walked
// with a depth limit and a budget of values, both far beyond any real scenario.
constexpr int kMaxDepth = 64;
constexpr long kMaxValues = 500000;

// Lines are reported for files, not for --set values (file "--set").
int LineOf(const YAML::Node& n, const std::string& file) {
  return n.Mark().is_null() || file == "--set" ? 0 : n.Mark().line + 1;
}

void CheckExpandedSize(const YAML::Node& n, const std::string& file, const std::string& path,
                       int depth, long* values) {
  const auto fail = [&](const std::string& rule) {
    throw InputError(file, LineOf(n, file), path, rule);
  };
  if (depth > kMaxDepth) {
    fail("nested deeper than " + std::to_string(kMaxDepth) + " levels (a self-referential alias?)");
  }
  if (++*values > kMaxValues) {
    fail("more than " + std::to_string(kMaxValues) +
         " values once aliases are expanded (limit of a scenario)");
  }
  if (n.IsMap()) {
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) {
        throw InputError(file, LineOf(kv.first, file), path,
                         "a map key must be a plain name, not a list or a map");
      }
      const std::string k = kv.first.Scalar();
      CheckExpandedSize(kv.second, file, path.empty() ? k : path + "." + k, depth + 1, values);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      CheckExpandedSize(n[i], file, path + "[" + std::to_string(i) + "]", depth + 1, values);
    }
  }
}

void CheckExpandedSize(const YAML::Node& n, const std::string& file, const std::string& path) {
  long values = 0;
  CheckExpandedSize(n, file, path, 0, &values);
}

// yaml-cpp keeps both entries of a duplicated key and lookups find the first: reject them.
void RejectDuplicateKeys(const YAML::Node& n, const std::string& file, const std::string& path) {
  if (n.IsMap()) {
    std::map<std::string, int> seen;
    for (const auto& kv : n) {
      const std::string k = kv.first.Scalar();
      const std::string p = path.empty() ? k : path + "." + k;
      const int line = kv.first.Mark().is_null() ? 0 : kv.first.Mark().line + 1;
      const auto [it, inserted] = seen.emplace(k, line);
      if (!inserted) {
        throw InputError(file, line, p,
                         "duplicate key (first given at line " + std::to_string(it->second) + ")");
      }
      RejectDuplicateKeys(kv.second, file, p);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      RejectDuplicateKeys(n[i], file, path + "[" + std::to_string(i) + "]");
    }
  }
}
}  // namespace

Node Node::Parse(const std::string& text, const std::string& file, const Schema& schema,
                 const std::string& schema_path) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.is_null() ? 0 : e.mark.line + 1, "",
                     "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) throw InputError(file, 1, "", "the document must be a map of keys");
  CheckExpandedSize(root, file, "");
  RejectDuplicateKeys(root, file, "");
  return Node(root, file, "", &schema, schema_path);
}

Node::Node(YAML::Node node, std::string file, std::string path, const Schema& schema)
    : Node(std::move(node), std::move(file), path, &schema, SchemaPathOf(path)) {}

Node::Node(YAML::Node node, std::string file, std::string path, const Schema* schema,
           std::string schema_path)
    : node_(std::move(node)),
      file_(std::move(file)),
      path_(std::move(path)),
      schema_(schema),
      schema_path_(std::move(schema_path)),
      used_(std::make_shared<Used>()) {}

int Node::line() const {
  const YAML::Mark m = node_.Mark();
  return m.is_null() ? 0 : m.line + 1;
}

void Node::Fail(const std::string& rule) const {
  const Place p = Locate(path_, node_.Mark(), true);
  throw InputError(p.file, p.line, p.key, rule);
}

void Node::SetOverrides(std::vector<Override> overrides) {
  overrides_ = std::make_shared<const std::vector<Override>>(std::move(overrides));
}

namespace {
// Whether `path` is `prefix` or lies under it (a key or element of it).
bool Under(const std::string& path, const std::string& prefix) {
  if (path.size() < prefix.size() || path.compare(0, prefix.size(), prefix) != 0) return false;
  return path.size() == prefix.size() || prefix.empty() || path[prefix.size()] == '.' ||
         path[prefix.size()] == '[';
}
}  // namespace

Node::Place Node::Locate(const std::string& key_path, const YAML::Mark& mark, bool own_mark) const {
  const int line = mark.is_null() ? 0 : mark.line + 1;
  if (overrides_) {
    // The latest override that set this value decides; or, for a map without a line of its
    // own (one an override made, or a base scenario's), the latest that set a key under it.
    for (auto it = overrides_->rbegin(); it != overrides_->rend(); ++it) {
      const bool set_here = Under(key_path, it->path);
      const bool set_below = !(own_mark && line > 0) && Under(it->path, key_path);
      if (!set_here && !set_below) continue;
      const OverrideSource& s = it->source;
      std::string key = key_path;  // --set keys are the document's paths
      if (s.file != "--set") key = set_here ? s.key + key_path.substr(it->path.size()) : s.key;
      return {s.file, set_here && own_mark && line > 0 ? line : s.line, key};
    }
  }
  // A node without a mark that no override set came from a base scenario.
  if (line == 0) return {file_ + " (base scenario)", 0, key_path};
  return {file_, line, key_path};
}

Node Node::Sub(YAML::Node n, std::string path, std::string schema_path) const {
  Node c(std::move(n), file_, std::move(path), schema_, std::move(schema_path));
  c.overrides_ = overrides_;
  return c;
}

std::string Node::KeyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      cur[j] =
          std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

const KeyDecl& Node::Declaration(const std::string& key) const {
  const std::string p = schema_path_.empty() ? key : schema_path_ + "." + key;
  const KeyDecl* d = schema_->Find(p);
  if (d == nullptr) {
    throw std::logic_error("key '" + p +
                           "' is read but not declared (declare it in scenarios/schema_*.cpp)");
  }
  return *d;
}

const KeyDecl& Node::Expect(const std::string& key, std::initializer_list<int> types) const {
  const KeyDecl& d = Declaration(key);
  for (const int t : types) {
    if (static_cast<int>(d.type) == t) return d;
  }
  throw std::logic_error("key '" + d.path + "' is declared as " + TypeText(d) +
                         " but read as another type");
}

// An explicit range is for a key whose declaration says the loader checks it itself; any
// other must be the declared one (so that the reference and the schema say what is checked).
const KeyDecl& Node::CheckRange(const KeyDecl& d, const Range& r) {
  if (d.range_text.empty() && !(r == d.range)) {
    throw std::logic_error("key '" + d.path + "' is read with the range '" + r.Describe() +
                           "' but declared with '" + d.range.Describe() + "'");
  }
  return d;
}

bool Node::Present(const std::string& key) const {
  if (!node_.IsMap()) Fail("must be a map of keys, found " + ScalarText(node_));
  used_->valid.insert(key);
  const bool has = static_cast<bool>(node_[key]);
  if (has) used_->keys.insert(key);
  return has;
}

bool Node::Has(const std::string& key) const {
  Declaration(key);
  return Present(key);
}

void Node::Declare(const std::string& key) const {
  Declaration(key);
  used_->valid.insert(key);
}

Node Node::RequireChild(const std::string& key) const {
  if (!Present(key)) {
    const Place p = Locate(KeyPath(key), node_.Mark(), false);
    throw InputError(
        p.file, p.line, p.key,
        "required key is missing" + (path_.empty() ? std::string() : " (in '" + path_ + "')"));
  }
  return Sub(node_[key], KeyPath(key), Declaration(key).path);
}

Node Node::Child(const std::string& key) const { return RequireChild(key); }

std::optional<Node> Node::OptionalChild(const std::string& key) const {
  if (!Has(key)) return std::nullopt;
  return RequireChild(key);
}

double Node::AsNumber(Range r) const {
  if (!node_.IsScalar()) Fail("must be a number, found " + ScalarText(node_));
  double v = 0.0;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    Fail("must be a number, found " + ScalarText(node_));
  }
  if (!std::isfinite(v)) Fail("must be a finite number, found " + ScalarText(node_));
  if (!r.Contains(v)) Fail(r.Describe() + ", found " + FormatNumber(v));
  return v;
}

namespace {
bool HasDefault(const KeyDecl& d) { return d.presence == Presence::Default; }
}  // namespace

double Node::ReadNumber(const std::string& key, const KeyDecl& d, const Range& r) const {
  if (!Present(key) && HasDefault(d)) return d.default_number;
  return RequireChild(key).AsNumber(r);
}

double Node::Number(const std::string& key) const {
  const KeyDecl& d = Expect(key, {int(KeyType::Number), int(KeyType::Integer)});
  return ReadNumber(key, d, d.range);
}

double Node::Number(const std::string& key, Range r) const {
  const KeyDecl& d = Expect(key, {int(KeyType::Number), int(KeyType::Integer)});
  return ReadNumber(key, CheckRange(d, r), r);
}

double Node::NumberOr(const std::string& key, double fallback) const {
  const KeyDecl& d = Expect(key, {int(KeyType::Number)});
  return Present(key) ? RequireChild(key).AsNumber(d.range) : fallback;
}

int Node::ReadInteger(const std::string& key, const KeyDecl& d, const Range& r) const {
  if (!Present(key) && HasDefault(d)) return static_cast<int>(d.default_number);
  const Node c = RequireChild(key);
  const double v = c.AsNumber(r);
  if (v != std::floor(v) || std::fabs(v) > 2e9)
    c.Fail("must be an integer, found " + FormatNumber(v));
  return static_cast<int>(v);
}

int Node::Integer(const std::string& key) const {
  const KeyDecl& d = Expect(key, {int(KeyType::Integer)});
  return ReadInteger(key, d, d.range);
}

int Node::Integer(const std::string& key, Range r) const {
  const KeyDecl& d = Expect(key, {int(KeyType::Integer)});
  return ReadInteger(key, CheckRange(d, r), r);
}

bool Node::Bool(const std::string& key) const {
  const KeyDecl& d = Expect(key, {int(KeyType::Boolean)});
  if (!Present(key) && HasDefault(d)) return d.default_text == "true";
  const Node c = RequireChild(key);
  if (c.node_.IsScalar()) {
    const std::string& s = c.node_.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
  }
  c.Fail("must be true or false, found " + ScalarText(c.node_));
}

bool Node::BoolOr(const std::string& key, bool fallback) const {
  const KeyDecl& d = Expect(key, {int(KeyType::Boolean)});
  if (!HasDefault(d) || d.default_text != (fallback ? "true" : "false"))
    throw std::logic_error("key '" + d.path + "' is read with a default it is not declared with");
  return Bool(key);
}

bool IsValidUtf8(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    unsigned long cp = 0;
    if (c < 0x80) {
      ++i;
      continue;
    }
    if ((c & 0xE0) == 0xC0) {
      n = 1;
      cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      n = 2;
      cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      n = 3;
      cp = c & 0x07;
    } else {
      return false;
    }
    for (std::size_t k = 1; k <= n; ++k) {
      if (i + k >= s.size()) return false;
      const auto d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (d & 0x3F);
    }
    // Overlong forms, UTF-16 surrogates and values beyond U+10FFFF are not UTF-8.
    static const unsigned long kMin[] = {0, 0x80, 0x800, 0x10000};
    if (cp < kMin[n] || (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF) return false;
    i += n + 1;
  }
  return true;
}

std::string Node::AsString() const {
  if (!node_.IsScalar()) Fail("must be a string, found " + ScalarText(node_));
  if (!IsValidUtf8(node_.Scalar())) Fail("must be UTF-8 text (found bytes that are not)");
  return node_.Scalar();
}

std::string Node::String(const std::string& key) const {
  const KeyDecl& d = Expect(key, {int(KeyType::String)});
  if (!Present(key) && HasDefault(d)) return d.default_text;
  return RequireChild(key).AsString();
}

std::string Node::StringOr(const std::string& key, const std::string& fallback) const {
  const KeyDecl& d = Expect(key, {int(KeyType::String)});
  if (HasDefault(d) && d.default_text != fallback)
    throw std::logic_error("key '" + d.path + "' is read with a default it is not declared with");
  return Present(key) ? RequireChild(key).AsString() : fallback;
}

std::string NameRule(const std::string& name) {
  if (name.empty()) return "must not be empty";
  if (name == "." || name == "..") return "must not be '.' or '..' (it names the output directory)";
  for (const char ch : name) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '/' || c == '\\')
      return "must not contain '/' or '\\' (it names the output directory runs/<name>/)";
    if (c < 0x20 || c == 0x7F) return "must not contain control characters";
  }
  return "";
}

std::string Node::Choice(const std::string& key) const {
  const KeyDecl& d = Expect(key, {int(KeyType::Choice)});
  if (!Present(key) && HasDefault(d)) return d.default_text;
  const std::string s = RequireChild(key).AsString();
  for (const auto& a : d.choices) {
    if (s == a) return s;
  }
  Sub(node_[key], KeyPath(key), d.path)
      .Fail("must be one of: " + Join(d.choices) + ", found '" + s + "'");
}

std::string Node::ChoiceOr(const std::string& key, const std::string& fallback,
                           const std::vector<std::string>& allowed) const {
  const KeyDecl& d = Expect(key, {int(KeyType::Choice)});
  if (!HasDefault(d) || d.default_text != fallback || d.choices != allowed)
    throw std::logic_error("key '" + d.path + "' is read with a default or choices it is not " +
                           "declared with");
  return Choice(key);
}

std::vector<double> Node::AsNumbers(std::size_t min_size, bool increasing, Range r) const {
  if (!node_.IsSequence()) Fail("must be a list of numbers, found " + ScalarText(node_));
  if (node_.size() < min_size) {
    Fail("must have at least " + std::to_string(min_size) + " entries, found " +
         std::to_string(node_.size()));
  }
  std::vector<double> out;
  out.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.push_back(Element(i).AsNumber(r));
    if (increasing && i > 0 && !(out[i] > out[i - 1])) {
      Element(i).Fail("breakpoints must be strictly increasing: entry " + std::to_string(i) +
                      " = " + FormatNumber(out[i]) + " <= entry " + std::to_string(i - 1) + " = " +
                      FormatNumber(out[i - 1]));
    }
  }
  return out;
}

std::vector<double> Node::ReadNumbers(const std::string& key, const KeyDecl& d,
                                      const Range& r) const {
  return RequireChild(key).AsNumbers(d.min_items, d.increasing, r);
}

std::vector<double> Node::Numbers(const std::string& key) const {
  const KeyDecl& d = Expect(key, {int(KeyType::Numbers)});
  return ReadNumbers(key, d, d.range);
}

std::vector<double> Node::Numbers(const std::string& key, Range r) const {
  const KeyDecl& d = Expect(key, {int(KeyType::Numbers)});
  return ReadNumbers(key, CheckRange(d, r), r);
}

Eigen::Vector3d Node::Vector3(const std::string& key) const {
  const KeyDecl& d = Expect(key, {int(KeyType::Vector3)});
  if (!Present(key) && HasDefault(d))
    return {d.default_vector[0], d.default_vector[1], d.default_vector[2]};
  const Node c = RequireChild(key);
  if (!c.node_.IsSequence() || c.node_.size() != 3) {
    c.Fail("must be a list of 3 numbers, found " + ScalarText(c.node_));
  }
  const std::vector<double> v = c.AsNumbers(3, false, d.range);
  return {v[0], v[1], v[2]};
}

Eigen::Vector3d Node::Vector3Or(const std::string& key, const Eigen::Vector3d& fallback) const {
  Expect(key, {int(KeyType::Vector3)});
  return Present(key) ? Vector3(key) : fallback;
}

Node Node::Element(std::size_t i) const {
  if (!node_.IsSequence()) Fail("must be a list, found " + ScalarText(node_));
  return Sub(node_[i], path_ + "[" + std::to_string(i) + "]", schema_path_ + "[]");
}

void Node::Finish() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (used_->keys.count(k) == 0) {
      const std::vector<std::string> valid(used_->valid.begin(), used_->valid.end());
      std::string rule = "unknown key";
      // A suggestion: a valid key sharing the unknown one's stem (pfa_per_sample -> pfa,
      // mass_lb -> mass_kg), else the nearest one when it is close (a typo).
      const std::string stem = k.substr(0, k.find('_'));
      std::string best;
      std::size_t best_d = std::string::npos;
      for (const bool by_stem : {true, false}) {
        for (const auto& v : valid) {
          const bool related = v == stem || k.rfind(v + "_", 0) == 0 || v.rfind(stem + "_", 0) == 0;
          const std::size_t d = EditDistance(k, v);
          if ((by_stem ? related : d <= std::max<std::size_t>(2, k.size() / 3)) && d < best_d)
            best_d = d, best = v;
        }
        if (!best.empty()) break;
      }
      if (!best.empty()) rule += ": did you mean '" + best + "'?";
      if (!valid.empty()) rule += " (valid keys here: " + Join(valid) + ")";
      // A key merged over a base has lost its own mark; its value still has one.
      const YAML::Mark m = kv.first.Mark().is_null() ? kv.second.Mark() : kv.first.Mark();
      const Place p = Locate(KeyPath(k), m, true);
      throw InputError(p.file, p.line, p.key, rule);
    }
  }
}

// A deep copy built through the node API, so that it carries no marks: errors in values
// given on the command line (or inherited from a base scenario) are reported without a line
// of the scenario file.
YAML::Node WithoutMarks(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Scalar:
      return YAML::Node(n.Scalar());
    case YAML::NodeType::Sequence: {
      YAML::Node out(YAML::NodeType::Sequence);
      for (const auto& e : n) out.push_back(WithoutMarks(e));
      return out;
    }
    case YAML::NodeType::Map: {
      YAML::Node out(YAML::NodeType::Map);
      for (const auto& kv : n) out[kv.first.Scalar()] = WithoutMarks(kv.second);
      return out;
    }
    default:
      return YAML::Node();
  }
}

void DeepMerge(YAML::Node& base, const YAML::Node& over) {
  for (const auto& kv : over) {
    const std::string key = kv.first.Scalar();
    YAML::Node dst = base[key];
    if (dst && dst.IsMap() && kv.second.IsMap()) {
      DeepMerge(dst, kv.second);
    } else {
      base[key] = kv.second;
    }
  }
}

Override ParseOverride(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set", 0, assignment, "must have the form key.path=value");
  }
  const std::string path = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
    CheckExpandedSize(value, "--set", path);
    RejectDuplicateKeys(value, "--set", path);
    value = WithoutMarks(value);
  } catch (const YAML::Exception& e) {
    throw InputError("--set", 0, path, "value is not valid YAML: " + e.msg);
  }
  return {path, value, {"--set", 0, path}};
}

void ApplyOverride(YAML::Node& root, const std::string& assignment) {
  ApplyOverride(root, ParseOverride(assignment));
}

void ApplyOverride(YAML::Node& root, const Override& o) {
  const std::string& path = o.path;
  const YAML::Node& value = o.value;
  const auto fail = [&o](const std::string& rule) {
    throw InputError(o.source.file, o.source.line, o.source.key, rule);
  };
  // Split "a.b[2].c" into tokens: map keys and [index] elements.
  struct Token {
    std::string key;
    long index = -1;
  };
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '.') {
      ++i;
      continue;
    }
    if (path[i] == '[') {
      const auto close = path.find(']', i);
      if (close == std::string::npos) fail("unclosed '['");
      const std::string num = path.substr(i + 1, close - i - 1);
      if (num.empty() || num.find_first_not_of("0123456789") != std::string::npos) {
        fail("index '" + num + "' must be a non-negative integer");
      }
      if (num.size() > 9) {
        fail("index '" + num + "' must be below 1000000000");
      }
      tokens.push_back({"", std::stol(num)});
      i = close + 1;
      continue;
    }
    const auto end = path.find_first_of(".[", i);
    tokens.push_back({path.substr(i, end == std::string::npos ? std::string::npos : end - i), -1});
    i = end == std::string::npos ? path.size() : end;
  }
  if (tokens.empty()) fail("empty key path");
  // yaml-cpp nodes are handles: walk with copies, assign through the last one.
  std::vector<YAML::Node> chain{root};
  for (std::size_t t = 0; t + 1 < tokens.size(); ++t) {
    YAML::Node cur = chain.back();
    const Token& tok = tokens[t];
    if (tok.index >= 0) {
      if (!cur.IsSequence() || static_cast<std::size_t>(tok.index) >= cur.size()) {
        fail("no list element [" + std::to_string(tok.index) + "]");
      }
      chain.push_back(cur[static_cast<std::size_t>(tok.index)]);
    } else {
      if (cur.IsScalar()) fail("'" + tok.key + "' runs through a scalar");
      if (!cur[tok.key]) cur[tok.key] = YAML::Node(YAML::NodeType::Map);
      chain.push_back(cur[tok.key]);
    }
  }
  YAML::Node parent = chain.back();
  const Token& last = tokens.back();
  if (last.index >= 0) {
    if (!parent.IsSequence() || static_cast<std::size_t>(last.index) >= parent.size()) {
      fail("no list element [" + std::to_string(last.index) + "]");
    }
    parent[static_cast<std::size_t>(last.index)] = value;
  } else {
    if (parent.IsScalar()) fail("'" + last.key + "' runs through a scalar");
    parent[last.key] = value;
  }
}

nlohmann::json YamlToJson(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Scalar:
      return n.Scalar();
    case YAML::NodeType::Sequence: {
      nlohmann::json a = nlohmann::json::array();
      for (const auto& e : n) a.push_back(YamlToJson(e));
      return a;
    }
    case YAML::NodeType::Map: {
      nlohmann::json m = nlohmann::json::object();
      for (const auto& kv : n) m[kv.first.Scalar()] = YamlToJson(kv.second);
      return m;
    }
    default:
      return nullptr;
  }
}

std::string Join(const std::vector<std::string>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + v[i];
  return out;
}

}  // namespace rocketsim::input
