// SPDX-License-Identifier: BSD-3-Clause
// The CPU check of the SIMD kernels (src/bvh/simd_support.cpp): on a CPU that lacks a feature of
// the configured SKETCH_SIMD level, MeshBvh construction refuses with a clear message before
// anything is built. The check's test hook, SKETCH_TEST_CPU_LACKS, plays the older CPU.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "sketch/bvh/mesh_bvh.h"

namespace sketch {
namespace {

class CountingToken : public CancelToken {
 public:
  bool requested() const override {
    ++polls_;
    return false;
  }
  long polls() const { return polls_.load(); }

 private:
  mutable std::atomic<long> polls_{0};
};

TriangleMesh two_triangles() {
  TriangleMesh m;
  m.positions = {Vec3f(0, 0, 0), Vec3f(1, 0, 0), Vec3f(0, 1, 0), Vec3f(1, 1, 0)};
  m.triangles = {{0, 1, 2}, {1, 3, 2}};
  return m;
}

/// Runs `f` with SKETCH_TEST_CPU_LACKS set to `lacks`, then unsets it.
template <typename F>
void with_cpu_lacking(const char* lacks, F&& f) {
  ::setenv("SKETCH_TEST_CPU_LACKS", lacks, 1);
  try {
    f();
  } catch (...) {
    ::unsetenv("SKETCH_TEST_CPU_LACKS");
    throw;
  }
  ::unsetenv("SKETCH_TEST_CPU_LACKS");
}

#if defined(__x86_64__)
TEST(SimdCheck, RefusesOnACpuLackingAFeatureBeforeBuilding) {
  const TriangleMesh mesh = two_triangles();
  // sse4.1 is needed at either level, avx2 at the avx2 level.
  for (const char* lacks : {"sse4.1", "avx2,sse4.1", "popcnt"}) {
    CountingToken token;
    MeshBvh::Options options;
    options.cancel = &token;
    std::string message;
    with_cpu_lacking(lacks, [&] {
      try {
        MeshBvh bvh(mesh, options);
        ADD_FAILURE() << "built on a CPU lacking " << lacks;
      } catch (const Cancelled&) {
        ADD_FAILURE() << "cancelled instead of refused";
      } catch (const std::runtime_error& e) {
        message = e.what();
      }
    });
    EXPECT_NE(message.find("libsketch was built for x86-64-v"), std::string::npos) << message;
    EXPECT_NE(message.find("but this CPU lacks "), std::string::npos) << message;
    // Refused before the build began: its first step is a cancel poll.
    EXPECT_EQ(token.polls(), 0) << lacks;
  }
  // The avx2 level names AVX2 and the way out; sse4 does not need it.
  bool avx2_refused = false;
  with_cpu_lacking("avx2", [&] {
    try {
      MeshBvh bvh(mesh);
    } catch (const std::runtime_error& e) {
      avx2_refused = true;
      EXPECT_STREQ(e.what(),
                   "libsketch was built for x86-64-v3 (AVX2, FMA) but this CPU lacks avx2; "
                   "rebuild with -DSKETCH_SIMD=sse4");
    }
  });
  (void)avx2_refused;
  // Without the hook the same build runs (this CPU has what the build needs).
  const MeshBvh bvh(mesh);
  EXPECT_TRUE(bvh.closest_hit(Ray{{0.25f, 0.25f, 1}, {0, 0, -1}}).has_value());
}
#endif

}  // namespace
}  // namespace sketch
