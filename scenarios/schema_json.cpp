#include "scenarios/schema_json.h"

#include <cmath>
#include <string>
#include <vector>

#include "scenarios/schema.h"

namespace rocketsim::scenarios {

using nlohmann::json;

namespace {

std::string Leaf(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

std::string Parent(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? "" : path.substr(0, dot);
}

// A bound as JSON: a whole number as an integer (12, not 12.0).
json Bound(double v) {
  if (v == std::floor(v) && std::fabs(v) < 1e15) return static_cast<long long>(v);
  return v;
}

// minimum / exclusiveMinimum / maximum / exclusiveMaximum of a range.
void AddBounds(const input::Range& r, json* s) {
  if (std::isfinite(r.lo)) (*s)[r.lo_open ? "exclusiveMinimum" : "minimum"] = Bound(r.lo);
  if (std::isfinite(r.hi)) (*s)[r.hi_open ? "exclusiveMaximum" : "maximum"] = Bound(r.hi);
}

json NumberSchema(const input::Range& r, bool integer) {
  json s = {{"type", integer ? "integer" : "number"}};
  AddBounds(r, &s);
  return s;
}

// `null` removes a key: allowed for every value.
json Nullable(json s) {
  if (s.contains("type") && s["type"].is_string()) {
    s["type"] = json::array({s["type"], "null"});
    if (s.contains("enum")) s["enum"].push_back(nullptr);
    return s;
  }
  return {{"anyOf", json::array({s, {{"type", "null"}}})}};
}

// A condition's values as JSON values of the condition key's type.
json ConditionValues(const Schema& schema, const std::string& section, const input::Condition& c) {
  const input::KeyDecl* k = schema.Find(section.empty() ? c.key : section + "." + c.key);
  json values = json::array();
  for (const auto& v : c.values) {
    if (k != nullptr && k->type == input::KeyType::Boolean) {
      values.push_back(v == "true");
    } else {
      values.push_back(v);
    }
  }
  return values;
}

// "if" of a list of conditions: they match when the condition keys have one of their values
// (an absent key counts with its default; in a partial document it may come from the base).
json ConditionSchema(const Schema& schema, const std::string& section,
                     const std::vector<input::Condition>& conditions, bool partial) {
  json s = {{"properties", json::object()}};
  json required = json::array();
  for (const auto& c : conditions) {
    s["properties"][c.key] = {{"enum", ConditionValues(schema, section, c)}};
    const input::KeyDecl* k = schema.Find(section.empty() ? c.key : section + "." + c.key);
    bool default_matches = false;
    if (k != nullptr && k->presence == input::Presence::Default) {
      for (const auto& v : c.values) default_matches = default_matches || v == k->default_text;
    }
    if (!partial && !default_matches) required.push_back(c.key);
  }
  if (!required.empty()) s["required"] = required;
  return s;
}

// The keys are given (a null value is no value: it removes the key).
json RequiredOf(const std::vector<std::string>& keys) {
  json props = json::object();
  for (const auto& k : keys) props[k] = {{"not", {{"type", "null"}}}};
  return {{"required", json(keys)}, {"properties", props}};
}

// Exactly one (or at most one) of a group's alternatives.
json GroupSchema(const input::KeyGroup& g, bool partial) {
  const auto& alts = g.alternatives;
  if (g.exactly && !partial) {
    json one_of = json::array();
    for (std::size_t i = 0; i < alts.size(); ++i) {
      json alt = RequiredOf(alts[i]);
      json others = json::array();
      for (std::size_t j = 0; j < alts.size(); ++j) {
        if (j == i) continue;
        for (const auto& k : alts[j]) others.push_back(RequiredOf({k}));
      }
      if (!others.empty()) alt["not"] = {{"anyOf", others}};
      one_of.push_back(alt);
    }
    return {{"oneOf", one_of}};
  }
  json pairs = json::array();
  for (std::size_t i = 0; i < alts.size(); ++i) {
    for (std::size_t j = i + 1; j < alts.size(); ++j) {
      for (const auto& a : alts[i]) {
        for (const auto& b : alts[j]) pairs.push_back(RequiredOf({a, b}));
      }
    }
  }
  if (pairs.empty()) return json::object();
  return {{"not", {{"anyOf", pairs}}}};
}

class Generator {
 public:
  Generator(const Schema& schema, bool partial) : schema_(schema), partial_(partial) {}

  json Object(const std::string& section, bool open) const {
    json props = json::object();
    json required = json::array();
    json all_of = json::array();
    for (const input::KeyDecl* k : schema_.KeysOf(section)) {
      const std::string leaf = Leaf(k->path);
      props[leaf] = Nullable(Value(*k));
      if (k->presence == input::Presence::Required && k->conditions.empty() && !partial_)
        required.push_back(leaf);
      if (!k->conditions.empty()) {
        json rule = {{"if", ConditionSchema(schema_, section, k->conditions, partial_)},
                     {"else", {{"not", RequiredOf({leaf})}}}};
        if (k->presence == input::Presence::Required && !partial_)
          rule["then"] = RequiredOf({leaf});
        all_of.push_back(rule);
      }
    }
    for (const auto& g : schema_.groups()) {
      if (g.section != section) continue;
      json rule = GroupSchema(g, partial_);
      if (rule.empty()) continue;
      if (!g.conditions.empty()) {
        rule = {{"if", ConditionSchema(schema_, section, g.conditions, partial_)}, {"then", rule}};
      }
      all_of.push_back(rule);
    }
    json s = {{"type", "object"}, {"properties", props}, {"additionalProperties", open}};
    if (!required.empty()) s["required"] = required;
    if (!all_of.empty()) s["allOf"] = all_of;
    return s;
  }

 private:
  json Value(const input::KeyDecl& k) const {
    json s;
    switch (k.type) {
      case input::KeyType::Number:
      case input::KeyType::Integer:
        s = NumberSchema(k.range, k.type == input::KeyType::Integer);
        break;
      case input::KeyType::Boolean:
        s = {{"type", "boolean"}};
        break;
      case input::KeyType::String:
        s = {{"type", "string"}};
        break;
      case input::KeyType::Choice:
        s = {{"type", "string"}, {"enum", k.choices}};
        break;
      case input::KeyType::Numbers:
        s = {{"type", "array"}, {"items", NumberSchema(k.range, false)}, {"minItems", k.min_items}};
        break;
      case input::KeyType::Vector3:
        s = {{"type", "array"},
             {"items", NumberSchema(k.range, false)},
             {"minItems", 3},
             {"maxItems", 3}};
        break;
      case input::KeyType::Choices:
        s = {{"type", "array"},
             {"items", {{"enum", k.choices}}},
             {"uniqueItems", true},
             {"minItems", 1}};
        break;
      case input::KeyType::Strings:
        s = {{"type", "array"}, {"items", {{"type", "string"}}}, {"minItems", 1}};
        break;
      case input::KeyType::Section:
        s = Object(k.path, k.open);
        break;
      case input::KeyType::SectionList:
        s = {{"type", "array"}, {"items", Object(k.path + "[]", k.open)}};
        break;
      case input::KeyType::Other:
        s = json::parse(k.json);
        break;
    }
    std::string text = k.description;
    if (!k.unit.empty() && k.type != input::KeyType::Section &&
        k.type != input::KeyType::SectionList)
      text += " [" + k.unit + "]";
    if (k.presence == input::Presence::Derived) text += "; default: " + k.default_text;
    if (!k.conditions.empty()) text += "; " + input::ConditionText(k.conditions);
    if (!k.rule.empty()) text += "; " + k.rule;
    if (!k.range_text.empty()) text += "; " + k.range_text;
    if (!text.empty()) s["description"] = text;
    if (k.presence == input::Presence::Default) {
      if (k.type == input::KeyType::Number || k.type == input::KeyType::Integer) {
        if (std::isfinite(k.default_number)) s["default"] = Bound(k.default_number);
      } else if (k.type == input::KeyType::Boolean) {
        s["default"] = k.default_text == "true";
      } else if (k.type == input::KeyType::Vector3) {
        s["default"] = {k.default_vector[0], k.default_vector[1], k.default_vector[2]};
      } else {
        s["default"] = k.default_text;
      }
    }
    return s;
  }

  const Schema& schema_;
  bool partial_;
};

}  // namespace

json JsonSchema(Document d) {
  const Schema& schema = DocumentSchema(d);
  json root = {{"$schema", "https://json-schema.org/draft/2020-12/schema"}};
  if (d == Document::Campaign) {
    root["title"] = "rocketsim Monte Carlo campaign";
    root["description"] =
        "A campaign file (rocketsim montecarlo); generated by `rocketsim schema --campaign`.";
    json full = Generator(schema, false).Object("", false);
    root.update(full);
    return root;
  }
  root["title"] = d == Document::Scenario ? "rocketsim scenario" : "rocketsim FDI replay";
  root["description"] =
      "A scenario file (rocketsim run, check); generated by `rocketsim schema`. With base: "
      "every key may come from the base scenario.";
  root["$defs"] = {{"full", Generator(schema, false).Object("", false)},
                   {"partial", Generator(schema, true).Object("", false)}};
  root["if"] = {{"required", {"base"}}};
  root["then"] = {{"$ref", "#/$defs/partial"}};
  root["else"] = {{"$ref", "#/$defs/full"}};
  return root;
}

}  // namespace rocketsim::scenarios
