// SPDX-License-Identifier: BSD-3-Clause
// Cancelling the mesh readers and the BVH build midway: they poll their CancelToken as they go
// and stop at the first poll that says so, long before the end of the work.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <sstream>
#include <string>

#include <vector>

#include "grid_mesh_files.h"
#include "sketch/bvh/bvh_builder.h"
#include "sketch/bvh/mesh_bvh.h"
#include "sketch/bvh/wide_bvh.h"
#include "sketch/cancel.h"
#include "sketch/mesh/obj_file.h"
#include "sketch/mesh/off_file.h"
#include "sketch/mesh/ply_file.h"
#include "sketch/mesh/stl_file.h"
#include "stl_test_writer.h"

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
  const auto soup =
      testing::stl_soup(read_ply_buffer(grid_mesh_text(kGrid, GridFormat::kBinaryPly), "grid.ply"));
  const std::string binary_stl = testing::binary_stl(soup), ascii_stl = testing::ascii_stl(soup);
  expect_stops_halfway("binary STL",
                       [&](const CancelToken* c) { return read_stl_buffer(binary_stl, "g", c); });
  expect_stops_halfway("ASCII STL",
                       [&](const CancelToken* c) { return read_stl_buffer(ascii_stl, "g", c); });
  // One poll every 65536 triangles at least, also when they all merge into three vertices.
  const std::vector<testing::StlTriangle> same(400000, soup[0]);
  CountingToken repeated;
  read_stl_buffer(testing::binary_stl(same), "same.stl", &repeated);
  EXPECT_GE(repeated.polls(), long(1 + same.size() / 65536));
  const std::string path = ::testing::TempDir() + "sketch_cancel_test.stl";
  testing::write_file(path, binary_stl);
  expect_stops_halfway("STL file", [&](const CancelToken* c) { return read_stl_file(path, c); });
  std::filesystem::remove(path);
}

// The stretches after the reading proper poll too: the checks of validate_mesh and the storing
// of the positions, every 65536 items of their passes, and they stop at the poll that says so.
TEST(Cancel, ValidationAndPositionsPollThroughout) {
  const TriangleMesh mesh =
      read_ply_buffer(grid_mesh_text(kGrid, GridFormat::kBinaryPly), "grid.ply");
  const std::size_t t = mesh.triangle_count(), v = mesh.positions.size();
  CountingToken whole;
  validate_mesh(mesh, &whole);
  // The poll at the start, then one every 65536 items of its two passes over the triangles and
  // one over the vertices.
  EXPECT_EQ(whole.polls(), long(1 + (2 * t + v) / 65536));
  for (long k = 1; k <= whole.polls(); ++k) {
    CountingToken stop(k);
    EXPECT_THROW(validate_mesh(mesh, &stop), Cancelled) << "poll " << k;
    EXPECT_EQ(stop.polls(), k);
  }
  std::vector<Vec3d> world(v);
  for (std::size_t i = 0; i < v; ++i)
    world[i] = mesh.world_position(i);
  TriangleMesh stored;
  CountingToken positions;
  set_world_positions(stored, world, &positions);
  EXPECT_EQ(positions.polls(), long(2 * v / 65536));  // the bounds, then the stores
  CountingToken stop(positions.polls());
  EXPECT_THROW(set_world_positions(stored, world, &stop), Cancelled);
}

/// How many nodes of `bvh` have at least `n` primitives below them (the nodes the build polls
/// at): leaves count theirs, inner nodes the sum of their children's.
std::size_t nodes_with_at_least(const Bvh& bvh, std::size_t n) {
  std::size_t found = 0;
  auto count = [&](auto&& self, std::uint32_t i) -> std::size_t {
    const BvhNode& node = bvh.nodes[i];
    const std::size_t below =
        node.is_leaf() ? node.count : self(self, node.first) + self(self, node.first + 1);
    if (below >= n) ++found;
    return below;
  };
  count(count, 0);
  return found;
}

// The build over boxes polls all through: while it makes the references, at every node of 4096
// primitives or more, and while it copies the finished tree out (the nodes into an array of
// their size, the primitive order): each of those loops every 65536 items.
TEST(Cancel, BvhBuildPollsFromStartToEnd) {
  const TriangleMesh mesh = read_ply_buffer(grid_mesh_text(300, GridFormat::kBinaryPly), "grid");
  std::vector<BBox> boxes;
  std::vector<Vec3f> centers;
  for (std::size_t k = 0; k < mesh.triangle_count(); ++k) {
    boxes.push_back(mesh.triangle_bounds(k));
    centers.push_back(boxes.back().center());
  }
  const std::size_t n = boxes.size();
  auto per_65536 = [](std::size_t items) { return long((items + 65535) / 65536); };
  SahConfig serial;
  serial.threads = 1;
  CountingToken whole;
  const Bvh bvh = build_sah(boxes, centers, serial, &whole);
  const long expected = per_65536(n)                            // the references
                        + long(nodes_with_at_least(bvh, 4096))  // the nodes
                        + per_65536(bvh.nodes.size())           // the nodes' copy
                        + per_65536(n);                         // the primitive order
  EXPECT_EQ(whole.polls(), expected);
  // Told to stop at any poll, the serial build stops right there.
  for (long k = 1; k <= whole.polls(); ++k) {
    CountingToken stop(k);
    EXPECT_THROW(build_sah(boxes, centers, serial, &stop), Cancelled) << "poll " << k;
    EXPECT_EQ(stop.polls(), k) << "poll " << k;
  }
  // In parallel the last poll comes as late: in the copy of the primitive order.
  SahConfig parallel;
  parallel.threads = 0;
  CountingToken all;
  const Bvh same = build_sah(boxes, centers, parallel, &all);
  EXPECT_EQ(same.nodes.size(), bvh.nodes.size());
  EXPECT_EQ(same.primitive_indices, bvh.primitive_indices);
  CountingToken last(all.polls());
  EXPECT_THROW(build_sah(boxes, centers, parallel, &last), Cancelled);
}

// The stages after the binary build poll too: the collapse to the wide tree before wide node 0,
// 4096, 8192, ..., and the leaf layout every 65536 triangles (serially). A serial MeshBvh build
// polls exactly: once before and after each of its three stages, the binary build's polls (as
// build_sah's over the same boxes), the collapse's and the layout's.
TEST(Cancel, MeshBvhPollsInEveryStage) {
  const TriangleMesh mesh = read_ply_buffer(grid_mesh_text(300, GridFormat::kBinaryPly), "grid");
  MeshBvh::Options options;
  options.build_threads = 1;
  options.keep_binary_tree = true;
  CountingToken whole;
  options.cancel = &whole;
  const MeshBvh bvh(mesh, options);

  CountingToken wide;
  const WideBvh collapsed = build_wide(bvh.bvh(), &wide);
  ASSERT_GT(collapsed.nodes.size(), 2u * 4096) << "too few wide nodes to poll several times";
  EXPECT_EQ(wide.polls(), long((collapsed.nodes.size() + 4095) / 4096));
  for (long k = 1; k <= wide.polls(); ++k) {
    CountingToken stop(k);
    EXPECT_THROW(build_wide(bvh.bvh(), &stop), Cancelled) << "poll " << k;
    EXPECT_EQ(stop.polls(), k);
  }

  std::vector<BBox> boxes;
  std::vector<Vec3f> centers;
  for (std::size_t k = 0; k < mesh.triangle_count(); ++k) {
    boxes.push_back(mesh.triangle_bounds(k));
    centers.push_back(boxes.back().center());
  }
  SahConfig sah = options.sah;
  sah.threads = 1;
  CountingToken binary;
  build_sah(boxes, centers, sah, &binary);
  const long layout = long(bvh.bvh().primitive_indices.size() / 65536);
  ASSERT_GE(layout, 2);
  EXPECT_EQ(whole.polls(), 4 + binary.polls() + wide.polls() + layout);
  // Told to stop at the layout's last poll, the build stops there.
  CountingToken stop(whole.polls() - 1);
  options.cancel = &stop;
  EXPECT_THROW(MeshBvh(mesh, options), Cancelled);
  EXPECT_EQ(stop.polls(), whole.polls() - 1);
}

TEST(Cancel, PlyFilesStopHalfway) {
  const std::string path = ::testing::TempDir() + "sketch_cancel_test.ply";
  const std::string text = grid_mesh_text(kGrid, GridFormat::kBinaryPly);
  testing::write_file(path, text);
  expect_stops_halfway("PLY file", [&](const CancelToken* c) { return read_ply_file(path, c); });
  // Faulting the mapped file in polls too (8 MiB at a time) before the parsing does.
  CountingToken file, buffer;
  read_ply_file(path, &file);
  read_ply_buffer(text, path, &buffer);
  EXPECT_GE(file.polls(), buffer.polls() + 1);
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
