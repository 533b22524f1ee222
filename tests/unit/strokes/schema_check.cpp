// SPDX-License-Identifier: BSD-3-Clause
#include "schema_check.h"

namespace sketch::testing {
namespace {

using Json = nlohmann::json;

bool has_type(const Json& v, const std::string& type) {
  if (type == "object") return v.is_object();
  if (type == "array") return v.is_array();
  if (type == "string") return v.is_string();
  if (type == "number") return v.is_number();
  if (type == "integer") return v.is_number_integer();
  if (type == "boolean") return v.is_boolean();
  if (type == "null") return v.is_null();
  return false;
}

class Checker {
 public:
  explicit Checker(const Json& root) : root_(root) {}

  void check(const Json& v, const Json& s, const std::string& where,
             std::vector<std::string>& out) const {
    if (s.is_boolean()) {
      if (!s.get<bool>()) out.push_back(where + ": not allowed");
      return;
    }
    if (s.contains("$ref")) {
      const std::string ref = s["$ref"];
      const std::string prefix = "#/$defs/";
      if (ref.rfind(prefix, 0) != 0) {
        out.push_back(where + ": unsupported $ref " + ref);
        return;
      }
      check(v, root_["$defs"][ref.substr(prefix.size())], where, out);
    }
    if (s.contains("type")) {
      bool ok = false;
      if (s["type"].is_array()) {
        for (const auto& t : s["type"])
          ok = ok || has_type(v, t);
      } else {
        ok = has_type(v, s["type"]);
      }
      if (!ok) {
        out.push_back(where + ": expected type " + s["type"].dump() + ", got " +
                      v.dump(-1).substr(0, 40));
        return;
      }
    }
    if (s.contains("const") && v != s["const"])
      out.push_back(where + ": expected " + s["const"].dump());
    if (s.contains("enum")) {
      bool found = false;
      for (const auto& e : s["enum"])
        found = found || e == v;
      if (!found) out.push_back(where + ": " + v.dump() + " not in " + s["enum"].dump());
    }
    if (v.is_number()) {
      if (s.contains("minimum") && v.get<double>() < s["minimum"].get<double>())
        out.push_back(where + ": below the minimum");
      if (s.contains("maximum") && v.get<double>() > s["maximum"].get<double>())
        out.push_back(where + ": above the maximum");
    }
    if (v.is_object()) {
      if (s.contains("required"))
        for (const auto& key : s["required"])
          if (!v.contains(key.get<std::string>()))
            out.push_back(where + ": missing required \"" + key.get<std::string>() + "\"");
      for (auto it = v.begin(); it != v.end(); ++it) {
        const std::string w = where + "." + it.key();
        if (s.contains("properties") && s["properties"].contains(it.key()))
          check(it.value(), s["properties"][it.key()], w, out);
        else if (s.contains("additionalProperties"))
          check(it.value(), s["additionalProperties"], w, out);
      }
    }
    if (v.is_array()) {
      if (s.contains("minItems") && v.size() < s["minItems"].get<std::size_t>())
        out.push_back(where + ": fewer than " + s["minItems"].dump() + " items");
      if (s.contains("maxItems") && v.size() > s["maxItems"].get<std::size_t>())
        out.push_back(where + ": more than " + s["maxItems"].dump() + " items");
      std::size_t first_free = 0;
      if (s.contains("prefixItems")) {
        const auto& prefix = s["prefixItems"];
        for (std::size_t i = 0; i < prefix.size() && i < v.size(); ++i)
          check(v[i], prefix[i], where + "[" + std::to_string(i) + "]", out);
        first_free = prefix.size();
      }
      if (s.contains("items"))
        for (std::size_t i = first_free; i < v.size(); ++i)
          check(v[i], s["items"], where + "[" + std::to_string(i) + "]", out);
    }
    for (const char* key : {"anyOf", "oneOf"}) {
      if (!s.contains(key)) continue;
      int matches = 0;
      for (const auto& option : s[key]) {
        std::vector<std::string> sub;
        check(v, option, where, sub);
        matches += sub.empty() ? 1 : 0;
      }
      if (matches == 0 || (std::string(key) == "oneOf" && matches > 1))
        out.push_back(where + ": matches " + std::to_string(matches) + " of " + key);
    }
  }

 private:
  const Json& root_;
};

}  // namespace

std::vector<std::string> check_schema(const nlohmann::json& value, const nlohmann::json& schema) {
  std::vector<std::string> out;
  Checker(schema).check(value, schema, "$", out);
  return out;
}

}  // namespace sketch::testing
