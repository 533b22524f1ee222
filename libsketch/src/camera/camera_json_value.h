// SPDX-License-Identifier: BSD-3-Clause
// Private to libsketch: the camera contract as nlohmann::json values.
#pragma once

#include <string>

#include "document/json_reading.h"
#include "sketch/camera/camera.h"

namespace sketch {

json_reading::Json camera_to_value(const Camera& camera);
/// Throws json_reading::ShapeError naming `place` and the field.
Camera camera_from_value(const json_reading::Json& value, const std::string& place);

}  // namespace sketch
