// SPDX-License-Identifier: BSD-3-Clause
// One sample of pen or mouse input, in display coordinates (DESIGN.md camera contract).
#pragma once

namespace sketch {

struct PenSample {
  double x = 0;         ///< display pixels, origin bottom-left, x right
  double y = 0;         ///< display pixels, y up
  double pressure = 1;  ///< 0..1 (a mouse draws with 1)
  double tilt_x = 0;    ///< degrees, -90..90, positive towards +x
  double tilt_y = 0;    ///< degrees, -90..90, positive towards +y
  double time = 0;      ///< seconds since the stroke began

  bool operator==(const PenSample&) const = default;
};

}  // namespace sketch
