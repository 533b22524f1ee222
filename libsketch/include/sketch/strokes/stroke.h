// SPDX-License-Identifier: BSD-3-Clause
// A stroke as drawn: every raw pen sample, the camera at drawing time and the settings used.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "sketch/camera/camera.h"
#include "sketch/strokes/pen_sample.h"

namespace sketch {

/// Where samples land.
enum class Placement {
  meshes,             ///< on meshes only
  plane,              ///< on drawing planes only
  meshes_then_plane,  ///< on meshes; where no mesh is hit, on a drawing plane
  first_hit_depth,    ///< on the view-parallel plane through the first hit (mesh or plane)
};

/// What happens where the stroke leaves every surface.
enum class OnMiss {
  split,  ///< the stroke is split into separate pieces (default)
  plane,  ///< missed samples are carried on a view-parallel plane at the last hit's depth
};

/// The defaults below are the only place a new stroke's settings are written: the app, the CLI
/// and the ParaView plugin (its properties and Sketch.xml's default_values, generated at
/// configure time) all start from them.
struct StrokeSettings {
  Placement placement = Placement::meshes;
  OnMiss on_miss = OnMiss::split;
  /// Only these surfaces may be drawn on (empty: all).
  std::vector<int> surfaces;
  /// Fitting tolerance in pixels at the stroke's depth (converted to world units with the
  /// drawing camera's pixel footprint).
  double tolerance_px = 0.5;
  /// A depth step between consecutive hits larger than this many pixel footprints (per pixel
  /// the pen moved, at least one) splits the stroke: it crossed a silhouette.
  double depth_jump_px = 4;
  /// Resampling spacing along the hits, in pixels at the stroke's depth.
  double spacing_px = 2;
  /// Passes of end-keeping Laplacian smoothing after resampling.
  int smoothing_passes = 2;
  /// A turn sharper than this (degrees) is a corner: the curve is not smoothed across it.
  double corner_angle_deg = 70;
  /// Stroke width at full pressure, pixels at the stroke's depth.
  double width_px = 3;
  /// Display offset along the surface normal, in pixel footprints (avoids z-fighting).
  double display_offset_px = 0.25;
  /// A one-piece stroke whose two ends come within this many pixels (on the screen it was drawn
  /// on) closes: its last point joins its first. 0 never closes.
  double close_px = 6;

  bool operator==(const StrokeSettings&) const = default;
};

/// The most samples one stroke may have. Stroke files (CSV) and documents refuse more, both
/// with stroke_sample_limit_message(), so that a hostile file cannot exhaust memory.
inline constexpr std::size_t kMaxStrokeSamples = 1'000'000;
/// "more than the limit of 1000000 samples in one stroke"
std::string stroke_sample_limit_message();

struct Stroke {
  std::vector<PenSample> samples;
  Camera camera;
  StrokeSettings settings;
};

const char* placement_name(Placement p);  ///< "meshes", "plane", "meshes-then-plane", ...
const char* on_miss_name(OnMiss m);       ///< "split", "plane"
/// Parse the names above; throw std::invalid_argument naming the accepted values.
Placement parse_placement(const std::string& name);
OnMiss parse_on_miss(const std::string& name);

}  // namespace sketch
