// SPDX-License-Identifier: BSD-3-Clause
// One decoded pen (or touch) report, in the tablet's own frame.
#pragma once

#include <cstdint>

#include "sketch/tablet/pen_fields.h"

namespace sketch::tablet {

/// The raw field values (after sign extension), as the device sent them. Absent fields are 0.
struct RawPenValues {
  std::int64_t x = 0, y = 0, pressure = 0, tilt_x = 0, tilt_y = 0;
  bool operator==(const RawPenValues&) const = default;
};

/// A pen state decoded from one input report.
/// Frame: u to the right, v downwards, origin at the active area's top-left as the device reports
/// it (HID X and Y), both 0..1. Tilt follows HID: tilt_x positive towards +u (right), tilt_y
/// positive towards +v (towards the user).
struct TabletReport {
  std::uint8_t report_id = 0;
  DigitizerKind kind = DigitizerKind::pen;
  double time = 0;        ///< seconds (recording timestamp, or since the session began)
  double u = 0;           ///< 0..1, left to right
  double v = 0;           ///< 0..1, top to bottom
  double pressure = 0;    ///< 0..1; tip ? 1 : 0 when the report has no Tip Pressure
  double tilt_x = 0;      ///< degrees, -90..90
  double tilt_y = 0;      ///< degrees, -90..90
  bool in_range = false;  ///< In Range; for reports without it, the tip switch
  bool tip = false;
  bool barrel = false;
  bool secondary_barrel = false;
  bool eraser = false;
  bool invert = false;
  RawPenValues raw;

  /// The pen is the eraser end (Invert while hovering, Eraser while touching).
  bool eraser_end() const { return eraser || invert; }
};

}  // namespace sketch::tablet
