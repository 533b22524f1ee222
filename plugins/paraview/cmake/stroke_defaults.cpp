// SPDX-License-Identifier: GPL-3.0-or-later
// Prints libsketch's defaults of a new stroke as CMake set() commands, so that the plugin's
// Sketch.xml (default_values) is generated from the one place they are written:
// sketch::StrokeSettings and sketch::ExportOptions. Run at configure time (try_run).
#include <charconv>
#include <cstdio>

#include "sketch/document/exports.h"
#include "sketch/strokes/stroke.h"

namespace {

void print(const char* name, double value) {
  char text[64];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;  // shortest round trip
  std::printf("set(SKETCH_DEFAULT_%s \"%.*s\")\n", name, static_cast<int>(end - text), text);
}

}  // namespace

int main() {
  const sketch::StrokeSettings s;
  // The plugin offers two placements (0 meshes, 1 first-hit-depth) and two OnMiss values.
  if (s.placement != sketch::Placement::meshes &&
      s.placement != sketch::Placement::first_hit_depth) {
    std::fprintf(stderr, "the default placement is not one the plugin offers\n");
    return 1;
  }
  print("PLACEMENT", s.placement == sketch::Placement::first_hit_depth ? 1 : 0);
  print("ON_MISS", s.on_miss == sketch::OnMiss::plane ? 1 : 0);
  print("TOLERANCE_PX", s.tolerance_px);
  print("SPACING_PX", s.spacing_px);
  print("SMOOTHING_PASSES", s.smoothing_passes);
  print("CORNER_ANGLE", s.corner_angle_deg);
  print("DEPTH_JUMP_PX", s.depth_jump_px);
  print("WIDTH_PX", s.width_px);
  print("POINTS_PER_SEGMENT", sketch::ExportOptions{}.points_per_segment);
  return 0;
}
