// SPDX-License-Identifier: BSD-3-Clause
// Shared by the camera and document fuzz targets: what every camera a reader returns must
// satisfy (the camera contract, DESIGN.md), and field-by-field equality for round trips.
#pragma once

#include <cmath>
#include <stdexcept>

#include "fuzz_common.h"
#include "sketch/camera/camera.h"

/// Finite, valid (validate() accepts it) and within the contract's ranges.
inline void check_camera(const sketch::Camera& c) {
  FUZZ_CHECK(sketch::is_finite(c.position) && sketch::is_finite(c.focal_point) &&
             sketch::is_finite(c.view_up));
  FUZZ_CHECK(std::isfinite(c.view_angle) && std::isfinite(c.parallel_scale));
  FUZZ_CHECK(std::isfinite(c.viewport_width) && c.viewport_width > 0);
  FUZZ_CHECK(std::isfinite(c.viewport_height) && c.viewport_height > 0);
  FUZZ_CHECK(!(c.focal_point == c.position));
  if (c.parallel_projection)
    FUZZ_CHECK(c.parallel_scale > 0);
  else
    FUZZ_CHECK(c.view_angle > 0 && c.view_angle < 180);
  bool valid = true;
  try {
    c.validate();
  } catch (const std::invalid_argument&) {
    valid = false;
  }
  FUZZ_CHECK(valid);
}

inline bool same_camera(const sketch::Camera& a, const sketch::Camera& b) {
  return a.position == b.position && a.focal_point == b.focal_point && a.view_up == b.view_up &&
         a.view_angle == b.view_angle && a.parallel_projection == b.parallel_projection &&
         a.parallel_scale == b.parallel_scale && a.viewport_width == b.viewport_width &&
         a.viewport_height == b.viewport_height;
}
