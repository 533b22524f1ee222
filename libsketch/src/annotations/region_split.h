// SPDX-License-Identifier: BSD-3-Clause
// Inside cut_region(): one mesh triangle split along the pieces of the closed curve that lie in
// it, and the split faces triangulated. Everything is in the triangle's barycentric frame
// (x, y) = (b1, b2): an affine image of the triangle, so orientations and the cyclic order of
// directions are those of the triangle itself, and points on edges 0 (y = 0) and 2 (x = 0)
// lie exactly on them.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace sketch::region_detail {

/// A point of a split triangle. Bit e of `mask` is set when the point lies on edge e of the
/// triangle (corner k lies on edges k and (k + 2) % 3): three points sharing a bit are
/// collinear exactly, whatever their rounded coordinates say.
struct SplitPoint {
  double x = 0, y = 0;
  std::uint8_t mask = 0;
  std::uint32_t point = 0;  ///< id in the cut mesh's points
};

/// A face of the split: a counter-clockwise ring of points (indices into TriangleSplit::points;
/// a ring may visit a point twice where the curve touches the triangle's boundary at one point
/// only), and the clockwise ring of a hole when the whole curve lies inside the triangle.
struct SplitFace {
  std::vector<std::uint32_t> ring;
  std::vector<std::uint32_t> hole;
  double area = 0;  ///< in the (b1, b2) frame, where the whole triangle is 1/2
};

struct TriangleSplit {
  // Input.
  std::vector<SplitPoint> points;
  /// The triangle's boundary, counter-clockwise: corner 0, the points on edge 0, corner 1, ...
  std::vector<std::uint32_t> cycle;
  /// The curve's segments inside the triangle (none lies along its boundary).
  std::vector<std::array<std::uint32_t, 2>> segments;
  // Output of split_triangle().
  std::vector<SplitFace> faces;
  /// Per boundary piece cycle[i] -> cycle[i + 1]: the face inside the triangle along it.
  std::vector<std::uint32_t> cycle_face;
  /// Per segment: the faces on its two sides.
  std::vector<std::array<std::uint32_t, 2>> segment_faces;
};

/// Finds the faces of the triangle cut by the segments (a planar graph traced face by face).
/// Throws RegionError when segments cross or overlap.
void split_triangle(TriangleSplit& split);

/// Appends a triangulation of `face` (ear clipping; indices into split.points, counter-
/// clockwise, no zero-area triangle).
void triangulate_face(const TriangleSplit& split, const SplitFace& face,
                      std::vector<std::array<std::uint32_t, 3>>& out);

}  // namespace sketch::region_detail
