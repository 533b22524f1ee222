// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/strokes/stroke.h"

#include <stdexcept>

namespace sketch {

std::string stroke_sample_limit_message() {
  return "more than the limit of " + std::to_string(kMaxStrokeSamples) + " samples in one stroke";
}

const char* placement_name(Placement p) {
  switch (p) {
    case Placement::meshes:
      return "meshes";
    case Placement::plane:
      return "plane";
    case Placement::meshes_then_plane:
      return "meshes-then-plane";
    case Placement::first_hit_depth:
      return "first-hit-depth";
  }
  return "meshes";
}

const char* on_miss_name(OnMiss m) {
  return m == OnMiss::plane ? "plane" : "split";
}

Placement parse_placement(const std::string& name) {
  for (Placement p : {Placement::meshes, Placement::plane, Placement::meshes_then_plane,
                      Placement::first_hit_depth})
    if (name == placement_name(p)) return p;
  throw std::invalid_argument(
      "placement must be meshes, plane, meshes-then-plane or "
      "first-hit-depth, not '" +
      name + "'");
}

OnMiss parse_on_miss(const std::string& name) {
  if (name == "split") return OnMiss::split;
  if (name == "plane") return OnMiss::plane;
  throw std::invalid_argument("on-miss must be split or plane, not '" + name + "'");
}

}  // namespace sketch
