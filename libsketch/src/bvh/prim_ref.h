// SPDX-License-Identifier: BSD-3-Clause
// Internal: the builders' primitive references, and the builders over them (bvh_builder.cpp),
// so MeshBvh can fill the references straight from the mesh without intermediate box arrays.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "sketch/bvh/bvh.h"
#include "sketch/bvh/bvh_builder.h"
#include "sketch/bvh/huge_page_allocator.h"
#include "sketch/geometry/bbox.h"

namespace sketch::detail {

/// A primitive as the builders move it around: its box, centre and index, in one place so that
/// binning and partitioning read memory in order.
struct PrimRef {
  BBox box;
  Vec3f center;
  std::uint32_t index;
};
// The SIMD binning and bounds load four floats at a time from box.lower, box.upper and center,
// ignoring the fourth lane: the box comes first, then the centre, and every load stays inside.
static_assert(offsetof(PrimRef, box) == 0 && offsetof(PrimRef, center) == sizeof(BBox),
              "PrimRef layout: box, then center");
static_assert(offsetof(PrimRef, center) + 4 * sizeof(float) <= sizeof(PrimRef),
              "the centre's four-float load stays inside the PrimRef");

/// The references of one build: tens of megabytes written once, so on huge pages (a fresh 4 KiB
/// page costs microseconds to fault in on a virtual machine). PrimRefs(n) is allocated, not
/// zero-filled (for 4M triangles the zeroing was 0.3 s with no cancel poll): MeshBvh fills every
/// element in polled chunks right after.
using PrimRefs = std::vector<PrimRef, UninitializedHugePageAllocator<PrimRef>>;

/// References for the primitives with finite, non-empty boxes and finite centres, in order.
PrimRefs make_refs(std::span<const BBox> boxes, std::span<const Vec3f> centers);

/// build_sah / build_median over references (in index order, usable ones only).
Bvh build_sah_refs(PrimRefs refs, const SahConfig& config, const CancelToken* cancel = nullptr);
Bvh build_median_refs(PrimRefs refs, const MedianConfig& config,
                      const CancelToken* cancel = nullptr);

}  // namespace sketch::detail
