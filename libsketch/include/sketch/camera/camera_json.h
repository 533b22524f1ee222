// SPDX-License-Identifier: BSD-3-Clause
// The camera contract's JSON form (DESIGN.md): camera.json files and every stroke's camera.
#pragma once

#include <string>

#include "sketch/camera/camera.h"
#include "sketch/io/parse_error.h"

namespace sketch {

/// {"position":[x,y,z], "focal_point":[x,y,z], "view_up":[x,y,z], "view_angle":30.0,
///  "parallel_projection":false, "parallel_scale":1.0, "viewport":[width,height]}
std::string camera_to_json(const Camera& camera);

/// Parses and validates; throws ParseError "SOURCE: place: what is wrong".
Camera camera_from_json(const std::string& text, const std::string& source);

/// Reads a camera.json file; throws ParseError naming the file.
Camera read_camera_file(const std::string& path);

}  // namespace sketch
