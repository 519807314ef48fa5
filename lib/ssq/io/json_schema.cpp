#include "ssq/io/json_schema.h"

#include <set>

namespace ssq::io {
namespace {

using nlohmann::json;

const std::set<std::string>& known_keywords() {
  static const std::set<std::string> keywords = {
      "$schema", "$id", "title", "description", "$defs", "$ref", "type", "enum", "const", "properties",
      "required", "additionalProperties", "items", "prefixItems", "minItems", "maxItems", "minimum", "maximum",
      "exclusiveMinimum", "minLength", "oneOf", "anyOf", "allOf", "default", "examples", "$comment"};
  return keywords;
}

std::string escape_pointer(const std::string& token) {
  std::string out;
  for (char c : token) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

bool has_type(const json& instance, const std::string& type) {
  if (type == "object") return instance.is_object();
  if (type == "array") return instance.is_array();
  if (type == "string") return instance.is_string();
  if (type == "boolean") return instance.is_boolean();
  if (type == "null") return instance.is_null();
  if (type == "number") return instance.is_number();
  if (type == "integer") {
    if (instance.is_number_integer()) return true;
    return instance.is_number_float() && instance.get<double>() == static_cast<double>(static_cast<long long>(instance.get<double>()));
  }
  return false;
}

class Validator {
 public:
  explicit Validator(const json& root) : root_(root) {}

  std::string check(const json& schema, const json& instance, const std::string& where) {
    if (schema.is_boolean()) return schema.get<bool>() ? "" : where + ": not allowed here";
    if (!schema.is_object()) return where + ": (schema error) schema is not an object";
    for (auto it = schema.begin(); it != schema.end(); ++it)
      if (!known_keywords().count(it.key())) return where + ": (schema error) unsupported keyword '" + it.key() + "'";

    if (schema.contains("$ref")) {
      const std::string ref = schema["$ref"];
      const std::string prefix = "#/$defs/";
      if (ref.rfind(prefix, 0) != 0 || !root_.contains("$defs") || !root_["$defs"].contains(ref.substr(prefix.size())))
        return where + ": (schema error) unresolvable $ref " + ref;
      std::string r = check(root_["$defs"][ref.substr(prefix.size())], instance, where);
      if (!r.empty()) return r;
    }
    if (schema.contains("type")) {
      const json& t = schema["type"];
      bool ok = false;
      std::string names;
      for (const auto& name : t.is_array() ? t : json::array({t})) {
        ok = ok || has_type(instance, name.get<std::string>());
        names += (names.empty() ? "" : " or ") + name.get<std::string>();
      }
      if (!ok) return where + ": expected " + names + ", found " + instance.type_name();
    }
    if (schema.contains("const") && instance != schema["const"])
      return where + ": expected " + schema["const"].dump() + ", found " + truncated(instance);
    if (schema.contains("enum")) {
      bool found = false;
      for (const auto& v : schema["enum"]) found = found || v == instance;
      if (!found) return where + ": " + truncated(instance) + " is not one of " + schema["enum"].dump();
    }
    if (instance.is_number()) {
      const double x = instance.get<double>();
      if (schema.contains("minimum") && x < schema["minimum"].get<double>())
        return where + ": " + instance.dump() + " is below the minimum " + schema["minimum"].dump();
      if (schema.contains("maximum") && x > schema["maximum"].get<double>())
        return where + ": " + instance.dump() + " is above the maximum " + schema["maximum"].dump();
      if (schema.contains("exclusiveMinimum") && !(x > schema["exclusiveMinimum"].get<double>()))
        return where + ": " + instance.dump() + " must be greater than " + schema["exclusiveMinimum"].dump();
    }
    if (instance.is_string() && schema.contains("minLength") &&
        instance.get_ref<const std::string&>().size() < schema["minLength"].get<std::size_t>())
      return where + ": string shorter than " + schema["minLength"].dump();
    if (instance.is_object()) {
      if (schema.contains("required"))
        for (const auto& key : schema["required"])
          if (!instance.contains(key.get<std::string>()))
            return where + ": missing required member \"" + key.get<std::string>() + "\"";
      const json* properties = schema.contains("properties") ? &schema["properties"] : nullptr;
      for (auto it = instance.begin(); it != instance.end(); ++it) {
        const std::string at = where + "/" + escape_pointer(it.key());
        if (properties && properties->contains(it.key())) {
          std::string r = check((*properties)[it.key()], it.value(), at);
          if (!r.empty()) return r;
        } else if (schema.contains("additionalProperties")) {
          std::string r = check(schema["additionalProperties"], it.value(), at);
          if (!r.empty()) return r == at + ": not allowed here" ? at + ": unknown member" : r;
        }
      }
    }
    if (instance.is_array()) {
      const std::size_t n = instance.size();
      if (schema.contains("minItems") && n < schema["minItems"].get<std::size_t>())
        return where + ": " + std::to_string(n) + " items, fewer than " + schema["minItems"].dump();
      if (schema.contains("maxItems") && n > schema["maxItems"].get<std::size_t>())
        return where + ": " + std::to_string(n) + " items, more than " + schema["maxItems"].dump();
      std::size_t first = 0;
      if (schema.contains("prefixItems")) {
        const json& prefix = schema["prefixItems"];
        for (; first < prefix.size() && first < n; ++first) {
          std::string r = check(prefix[first], instance[first], where + "/" + std::to_string(first));
          if (!r.empty()) return r;
        }
      }
      if (schema.contains("items"))
        for (std::size_t i = first; i < n; ++i) {
          std::string r = check(schema["items"], instance[i], where + "/" + std::to_string(i));
          if (!r.empty()) return r;
        }
    }
    if (schema.contains("allOf"))
      for (const auto& sub : schema["allOf"]) {
        std::string r = check(sub, instance, where);
        if (!r.empty()) return r;
      }
    if (schema.contains("anyOf")) {
      std::string first_reason;
      bool ok = false;
      for (const auto& sub : schema["anyOf"]) {
        std::string r = check(sub, instance, where);
        if (r.empty()) { ok = true; break; }
        if (first_reason.empty()) first_reason = r;
      }
      if (!ok) return first_reason.empty() ? where + ": matches none of anyOf" : first_reason;
    }
    if (schema.contains("oneOf")) {
      int matches = 0;
      std::string first_reason;
      for (const auto& sub : schema["oneOf"]) {
        std::string r = check(sub, instance, where);
        if (r.empty()) ++matches;
        else if (first_reason.empty()) first_reason = r;
      }
      if (matches == 0) return first_reason;
      if (matches > 1) return where + ": matches more than one alternative of oneOf";
    }
    return "";
  }

 private:
  static std::string truncated(const json& j) {
    std::string s = j.dump();
    return s.size() > 40 ? s.substr(0, 40) + "..." : s;
  }
  const json& root_;
};

}  // namespace

std::string schema_violation(const nlohmann::json& schema, const nlohmann::json& instance) {
  Validator validator(schema);
  std::string result = validator.check(schema, instance, "");
  if (!result.empty() && result[0] == ':') result = "/" + result;  // the document root
  return result;
}

}  // namespace ssq::io
