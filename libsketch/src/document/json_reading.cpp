// SPDX-License-Identifier: BSD-3-Clause
#include "json_reading.h"

#include <cmath>
#include <limits>

namespace sketch::json_reading {

void fail(const std::string& place, const std::string& what) {
  throw ShapeError(place, what);
}

ParseError parse_error(const std::string& name, const ShapeError& e) {
  if (e.place().empty()) return ParseError(name, e.message());
  return ParseError::at_json(name, e.place(), e.message());
}

std::string kind_of(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::object:
      return "an object";
    case Json::value_t::array:
      return "an array";
    case Json::value_t::string:
      return "a string";
    case Json::value_t::boolean:
      return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float:
      return "a number";
    default:
      return "an unsupported value";
  }
}

const Json& object(const Json& j, const std::string& place) {
  if (!j.is_object()) fail(place, "expected an object, got " + kind_of(j));
  return j;
}

const Json& member(const Json& obj, const char* key, const std::string& place) {
  object(obj, place);
  auto it = obj.find(key);
  if (it == obj.end()) fail(place, std::string("missing \"") + key + "\"");
  return *it;
}

const Json* optional_member(const Json& obj, const char* key) {
  if (!obj.is_object()) return nullptr;
  auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

const Json& array(const Json& j, const std::string& place, std::size_t max_size,
                  std::size_t exact) {
  if (!j.is_array()) fail(place, "expected an array, got " + kind_of(j));
  if (exact > 0 && j.size() != exact)
    fail(place, "expected " + std::to_string(exact) + " elements, got " + std::to_string(j.size()));
  if (j.size() > max_size)
    fail(place, std::to_string(j.size()) + " elements is more than the limit of " +
                    std::to_string(max_size));
  return j;
}

double number(const Json& j, const std::string& place) {
  if (!j.is_number()) fail(place, "expected a number, got " + kind_of(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(place, "the number is not finite");
  return v;
}

long long integer(const Json& j, const std::string& place, long long lo, long long hi) {
  if (!j.is_number_integer()) fail(place, "expected an integer, got " + kind_of(j));
  long long v;
  if (j.is_number_unsigned()) {
    const auto u = j.get<unsigned long long>();
    if (u > static_cast<unsigned long long>(std::numeric_limits<long long>::max()))
      fail(place, "integer out of range");
    v = static_cast<long long>(u);
  } else {
    v = j.get<long long>();
  }
  if (v < lo || v > hi)
    fail(place, std::to_string(v) + " is out of range [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]");
  return v;
}

bool boolean(const Json& j, const std::string& place) {
  if (!j.is_boolean()) fail(place, "expected true or false, got " + kind_of(j));
  return j.get<bool>();
}

std::string string(const Json& j, const std::string& place, std::size_t max_size) {
  if (!j.is_string()) fail(place, "expected a string, got " + kind_of(j));
  const auto& s = j.get_ref<const std::string&>();
  if (s.size() > max_size) fail(place, "string longer than " + std::to_string(max_size));
  return s;
}

Vec3d vec3(const Json& j, const std::string& place) {
  array(j, place, 3, 3);
  return {number(j[0], at(place, 0)), number(j[1], at(place, 1)), number(j[2], at(place, 2))};
}

Json to_json(const Vec3d& v) {
  return Json::array({v.x, v.y, v.z});
}

std::string at(const std::string& place, std::size_t index) {
  return place + "[" + std::to_string(index) + "]";
}

std::string dot(const std::string& place, const char* key) {
  return place.empty() ? std::string(key) : place + "." + key;
}

Json parse_limited(const std::string& text, int max_depth) {
  auto limit = [max_depth](int depth, Json::parse_event_t, Json&) {
    if (depth > max_depth)
      throw ShapeError("nested deeper than " + std::to_string(max_depth) + " levels");
    return true;
  };
  try {
    return Json::parse(text, limit);
  } catch (const Json::exception& e) {
    // parse_error, and out_of_range for a number too large for a double ("1e400"): both
    // are bad input, reported as ShapeError like any other.
    std::string what = e.what();
    // Drop nlohmann's "[json.exception.parse_error.101] " prefix.
    if (auto p = what.find("] "); what.rfind("[json.exception", 0) == 0 && p != std::string::npos)
      what = what.substr(p + 2);
    const bool truncated = what.find("end of input") != std::string::npos;
    throw ShapeError(std::string(truncated ? "truncated or not valid JSON: " : "not valid JSON: ") +
                     what);
  }
}

}  // namespace sketch::json_reading
