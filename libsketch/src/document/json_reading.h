// SPDX-License-Identifier: BSD-3-Clause
// Private to libsketch: reading nlohmann::json values with errors that say where and what.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <stdexcept>
#include <string>

#include "sketch/geometry/vec.h"
#include "sketch/io/parse_error.h"

namespace sketch::json_reading {

using Json = nlohmann::json;

/// "PLACE: WHAT"; the document and camera code turn it into a ParseError naming the file.
class ShapeError : public std::runtime_error {
 public:
  ShapeError(std::string place, std::string what)
      : std::runtime_error(place.empty() ? what : place + ": " + what),
        place_(std::move(place)),
        what_(std::move(what)) {}
  explicit ShapeError(std::string what) : ShapeError("", std::move(what)) {}
  const std::string& place() const { return place_; }  ///< "strokes[2].width", "" for the whole
  const std::string& message() const { return what_; }

 private:
  std::string place_;
  std::string what_;
};

/// The ParseError for a ShapeError in the file `name`.
ParseError parse_error(const std::string& name, const ShapeError& e);

[[noreturn]] void fail(const std::string& place, const std::string& what);
/// "a number", "a string", "an array", ... for messages.
std::string kind_of(const Json& j);

const Json& member(const Json& object, const char* key, const std::string& place);
const Json* optional_member(const Json& object, const char* key);
const Json& object(const Json& j, const std::string& place);
/// An array with at most `max_size` elements (and exactly `exact` when exact > 0).
const Json& array(const Json& j, const std::string& place, std::size_t max_size,
                  std::size_t exact = 0);
double number(const Json& j, const std::string& place);  ///< finite
long long integer(const Json& j, const std::string& place, long long lo, long long hi);
bool boolean(const Json& j, const std::string& place);
std::string string(const Json& j, const std::string& place, std::size_t max_size = 1 << 20);
Vec3d vec3(const Json& j, const std::string& place);

Json to_json(const Vec3d& v);

/// "strokes[3]" from "strokes" and 3; "camera.position" from "camera" and "position".
std::string at(const std::string& place, std::size_t index);
std::string dot(const std::string& place, const char* key);

/// Parses with a nesting limit; throws ShapeError("", message) for bad or truncated JSON.
Json parse_limited(const std::string& text, int max_depth = 64);

}  // namespace sketch::json_reading
