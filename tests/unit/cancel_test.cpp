// Cancelling the mesh readers and the BVH build midway: they poll their CancelToken as they go
// and stop at the first poll that says so, long before the end of the work.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <sstream>
#include <string>

#include "grid_mesh_files.h"
#include "sketch/cancel.h"
#include "sketch/bvh/mesh_bvh.h"
#include "sketch/mesh/obj_file.h"
#include "sketch/mesh/off_file.h"
#include "sketch/mesh/ply_file.h"

namespace sketch {
namespace {

using testing::grid_mesh_text;
using testing::GridFormat;

constexpr int kGrid = 400;  // 320,000 triangles: several polls in every reader

/// Counts the polls; says "stop" from poll number `stop_at` on (never when 0).
class CountingToken : public CancelToken {
 public:
  explicit CountingToken(long stop_at = 0) : stop_at_(stop_at) {}
  bool requested() const override {
    const long n = polls_.fetch_add(1, std::memory_order_relaxed) + 1;
    return stop_at_ > 0 && n >= stop_at_;
  }
  long polls() const { return polls_.load(); }

 private:
  long stop_at_;
  mutable std::atomic<long> polls_{0};
};

/// The polls a whole read of `text` makes; then a read told to stop halfway must throw
/// Cancelled at that very poll (it stopped there, not at the end).
template <typename Read>
void expect_stops_halfway(const std::string& what, Read read) {
  CountingToken whole;
  const TriangleMesh full = read(&whole);
  EXPECT_EQ(full.triangle_count(), 2u * kGrid * kGrid) << what;
  ASSERT_GE(whole.polls(), 4) << what << ": too few polls to stop midway";
  const long half = whole.polls() / 2;
  CountingToken halfway(half);
  EXPECT_THROW(read(&halfway), Cancelled) << what;
  EXPECT_EQ(halfway.polls(), half) << what << " went on after it was told to stop";
  // Already cancelled: nothing is read.
  CancelToken cancelled;
  cancelled.cancel();
  EXPECT_THROW(read(&cancelled), Cancelled) << what;
}

TEST(Cancel, EveryReaderStopsHalfway) {
  for (GridFormat format : {GridFormat::kBinaryPly, GridFormat::kAsciiPly}) {
    const std::string text = grid_mesh_text(kGrid, format);
    expect_stops_halfway(
        format == GridFormat::kBinaryPly ? "binary PLY" : "ASCII PLY",
        [&](const CancelToken* c) { return read_ply_buffer(text, "grid.ply", c); });
    expect_stops_halfway("PLY stream", [&](const CancelToken* c) {
      std::istringstream in(text);
      return read_ply(in, "grid.ply", c);
    });
  }
  const std::string obj = grid_mesh_text(kGrid, GridFormat::kObj);
  expect_stops_halfway("OBJ", [&](const CancelToken* c) {
    std::istringstream in(obj);
    return read_obj(in, "grid.obj", c);
  });
  const std::string off = grid_mesh_text(kGrid, GridFormat::kOff);
  expect_stops_halfway("OFF", [&](const CancelToken* c) {
    std::istringstream in(off);
    return read_off(in, "grid.off", c);
  });
}

TEST(Cancel, PlyFilesStopHalfway) {
  const std::string path = ::testing::TempDir() + "sketch_cancel_test.ply";
  testing::write_file(path, grid_mesh_text(kGrid, GridFormat::kBinaryPly));
  expect_stops_halfway("PLY file", [&](const CancelToken* c) { return read_ply_file(path, c); });
  std::filesystem::remove(path);
}

/// The polls of a whole build; a build told to stop halfway throws Cancelled and makes about
/// that many polls (a few more in parallel: the other threads stop at their next poll).
void expect_build_stops_halfway(const TriangleMesh& mesh, MeshBvh::Options options) {
  const std::string what = "build_threads " + std::to_string(options.build_threads) + ", " +
                           (options.builder == BvhBuilder::sah ? "sah" : "median");
  CountingToken whole;
  options.cancel = &whole;
  const MeshBvh full(mesh, options);
  ASSERT_GE(whole.polls(), 20) << what;
  const long half = whole.polls() / 2;
  CountingToken halfway(half);
  options.cancel = &halfway;
  EXPECT_THROW(MeshBvh(mesh, options), Cancelled) << what;
  EXPECT_GE(halfway.polls(), half) << what;
  if (options.build_threads == 1)
    EXPECT_EQ(halfway.polls(), half) << what << " went on after it was told to stop";
  else
    EXPECT_LT(halfway.polls(), whole.polls()) << what << " went on to the end";
  // Nothing is left behind: the next build (same thread pool) gives the same tree.
  options.cancel = nullptr;
  const MeshBvh again(mesh, options);
  EXPECT_EQ(again.wide().nodes.size(), full.wide().nodes.size()) << what;
  EXPECT_EQ(again.stats().sah_cost, full.stats().sah_cost) << what;
}

TEST(Cancel, BvhBuildStopsHalfway) {
  const TriangleMesh mesh = read_ply_buffer(grid_mesh_text(250, GridFormat::kBinaryPly), "grid");
  for (int threads : {1, 0, 2}) {
    MeshBvh::Options options;
    options.build_threads = threads;
    expect_build_stops_halfway(mesh, options);
  }
  MeshBvh::Options median;
  median.builder = BvhBuilder::median;
  median.build_threads = 1;
  expect_build_stops_halfway(mesh, median);
  CancelToken cancelled;
  cancelled.cancel();
  MeshBvh::Options options;
  options.cancel = &cancelled;
  EXPECT_THROW(MeshBvh(mesh, options), Cancelled);
}

// The token is for the build only: the binary tree that bvh() rebuilds later never sees it.
TEST(Cancel, LaterRebuildsIgnoreTheToken) {
  const TriangleMesh mesh = read_ply_buffer(grid_mesh_text(50, GridFormat::kBinaryPly), "grid");
  auto token = std::make_unique<CancelToken>();
  MeshBvh::Options options;
  options.cancel = token.get();
  const MeshBvh bvh(mesh, options);
  token.reset();  // gone, as the app's is once the job ends
  EXPECT_GT(bvh.bvh().nodes.size(), 0u);
}

}  // namespace
}  // namespace sketch
