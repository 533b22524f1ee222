// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/camera/camera_json.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "camera_json_value.h"

namespace sketch {

using namespace json_reading;

Json camera_to_value(const Camera& c) {
  Json j = Json::object();
  j["position"] = to_json(c.position);
  j["focal_point"] = to_json(c.focal_point);
  j["view_up"] = to_json(c.view_up);
  j["view_angle"] = c.view_angle;
  j["parallel_projection"] = c.parallel_projection;
  j["parallel_scale"] = c.parallel_scale;
  j["viewport"] = Json::array({c.viewport_width, c.viewport_height});
  return j;
}

Camera camera_from_value(const Json& j, const std::string& place) {
  object(j, place);
  Camera c;
  c.position = vec3(member(j, "position", place), dot(place, "position"));
  c.focal_point = vec3(member(j, "focal_point", place), dot(place, "focal_point"));
  c.view_up = vec3(member(j, "view_up", place), dot(place, "view_up"));
  c.view_angle = number(member(j, "view_angle", place), dot(place, "view_angle"));
  if (const Json* p = optional_member(j, "parallel_projection"))
    c.parallel_projection = boolean(*p, dot(place, "parallel_projection"));
  if (const Json* s = optional_member(j, "parallel_scale"))
    c.parallel_scale = number(*s, dot(place, "parallel_scale"));
  const std::string vp = dot(place, "viewport");
  const Json& viewport = array(member(j, "viewport", place), vp, 2, 2);
  c.viewport_width = number(viewport[0], at(vp, 0));
  c.viewport_height = number(viewport[1], at(vp, 1));
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    fail(place, e.what());
  }
  return c;
}

std::string camera_to_json(const Camera& camera) {
  return camera_to_value(camera).dump(2) + "\n";
}

Camera camera_from_json(const std::string& text, const std::string& source) {
  try {
    return camera_from_value(parse_limited(text), "");
  } catch (const ShapeError& e) {
    throw parse_error(source, e);
  }
}

Camera read_camera_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, "cannot read the camera file");
  std::ostringstream text;
  text << in.rdbuf();
  return camera_from_json(text.str(), path);
}

}  // namespace sketch
