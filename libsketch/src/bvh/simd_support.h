// SPDX-License-Identifier: BSD-3-Clause
// Internal: the CPU check of the SIMD kernels. Only mesh_bvh_queries.cpp is compiled with
// SKETCH_SIMD's -march (x86-64-v2 or -v3); the rest of libsketch, this check included, is
// baseline x86-64, so the check can run, and refuse, on any x86-64 CPU.
#pragma once

namespace sketch::detail {

/// Throws std::runtime_error naming the missing feature when this CPU cannot run the kernels
/// libsketch was built with. Called before any kernel can run (the MeshBvh constructor).
/// Test hook: features named in the environment variable SKETCH_TEST_CPU_LACKS (comma
/// separated, e.g. "avx2,sse4.1") count as missing.
void require_simd_support();

}  // namespace sketch::detail
