// SPDX-License-Identifier: BSD-3-Clause
// Mapping the tablet's active area (u, v in 0..1, origin top-left, v down) onto a region of the
// display (DESIGN.md camera contract: pixels, origin bottom-left, y up).
#pragma once

#include "sketch/strokes/pen_sample.h"
#include "sketch/tablet/pen_fields.h"
#include "sketch/tablet/pressure_curve.h"
#include "sketch/tablet/tablet_report.h"

namespace sketch::tablet {

/// How far the tablet is turned clockwise, as the user sees it from above. 180 is the usual
/// left-handed setup; with 90 the tablet's top edge points to the user's right.
enum class Rotation { r0 = 0, r90 = 90, r180 = 180, r270 = 270 };

/// Throws std::invalid_argument unless degrees is 0, 90, 180 or 270.
Rotation rotation_from_degrees(int degrees);

/// A rectangle in tablet coordinates (u, v in 0..1).
struct TabletArea {
  double u0 = 0, v0 = 0, u1 = 1, v1 = 1;
};

/// A rectangle in display coordinates (origin bottom-left, y up).
struct DisplayRect {
  double x = 0, y = 0, width = 1, height = 1;
};

struct AreaMappingSettings {
  DisplayRect target;  ///< the viewport or screen region
  TabletArea area;     ///< the part of the tablet in use (whole tablet by default)
  Rotation rotation = Rotation::r0;
  bool preserve_aspect = true;  ///< letterbox (true) or stretch to the whole target (false)
  /// Width / height of the whole active area in physical units (see tablet_aspect()).
  double tablet_aspect = 1;
};

/// Width/height of the active area: from the physical ranges when X and Y both declare one with
/// the same unit and exponent, else from the logical ranges.
double tablet_aspect(const PenReportLayout& layout);

class AreaMapping {
 public:
  /// Throws std::invalid_argument for an empty area or target, or a non-positive aspect.
  explicit AreaMapping(const AreaMappingSettings& settings);

  /// Display point of tablet point (u, v). Points outside the area are clamped to its edge.
  void map(double u, double v, double& x, double& y) const;
  /// Tablet-frame tilt (x right, y towards the user) to display-frame tilt (x right, y up).
  void map_tilt(double tilt_u, double tilt_v, double& tilt_x, double& tilt_y) const;
  /// The display rectangle the area lands on (inside the target when letterboxed).
  const DisplayRect& active_rect() const { return active_; }

  const AreaMappingSettings& settings() const { return settings_; }

 private:
  /// Rotated, area-normalised coordinates: a right, b down, both 0..1 as the user sees it.
  void to_user(double u, double v, double& a, double& b) const;

  AreaMappingSettings settings_;
  DisplayRect active_;
};

/// A PenSample (display coordinates, curved pressure, display-frame tilt) of a decoded report.
/// `time_origin` is subtracted from the report time.
PenSample to_pen_sample(const TabletReport& report, const AreaMapping& mapping,
                        const PressureCurve& curve, double time_origin = 0);

}  // namespace sketch::tablet
