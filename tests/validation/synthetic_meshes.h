// SPDX-License-Identifier: GPL-3.0-or-later
// Meshes made for the validation: a jittered sphere (closed, irregular float coordinates) and
// lattice height fields whose coordinates are exact binary fractions, so that edge midpoints
// are exactly representable and aimed rays pass exactly through edges and vertices.
#pragma once

#include <cstdint>

#include "sketch/mesh/mesh.h"

namespace sketch::validation {

/// Closed UV sphere of `rings` x `segments` quads (fans at the poles), every vertex moved by a
/// random radial and tangential jitter of up to `jitter` times the edge length.
TriangleMesh jittered_sphere(int rings, int segments, double jitter, const Vec3d& center,
                             double radius, std::uint64_t seed);

/// n x n cells of size 2^-6 starting at `origin` (which should be a multiple of 2^-6): heights
/// are multiples of 2^-10, flat (exactly 0) on a third of the cells so that triangles there are
/// coplanar, and quads are split along alternating diagonals.
TriangleMesh lattice_height_field(int n, const Vec3f& origin, std::uint64_t seed);

}  // namespace sketch::validation
