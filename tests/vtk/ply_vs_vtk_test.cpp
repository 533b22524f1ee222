// SPDX-License-Identifier: GPL-3.0-or-later
// Our PLY reader against vtkPLYReader + to_triangle_mesh: the same triangles, in the same
// order, on the same vertices, for every PLY file the project has at hand; and where they
// differ on purpose (double coordinates), ours keeps the precision VTK's float points lose.
#include <gtest/gtest.h>
#include <vtkNew.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/vtk_mesh_adapter.h"
#include "sketch/mesh/ply_file.h"

namespace sketch {
namespace {

namespace fs = std::filesystem;

TriangleMesh read_with_vtk(const std::string& path) {
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return app::to_triangle_mesh(reader->GetOutput());
}

/// Every .ply file under the project's data folders.
std::vector<std::string> ply_files() {
  std::vector<std::string> files;
  for (const char* dir : {SKETCH_CGAL_MESH_DIR, SKETCH_TEST_DATA, SKETCH_SAMPLE_DIR}) {
    std::error_code ec;
    if (std::string(dir).empty() || !fs::is_directory(dir, ec)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(dir, ec))
      if (entry.is_regular_file() && entry.path().extension() == ".ply")
        files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// World positions agree within float rounding: VTK rounds each coordinate to float, we round
/// its offset from our origin.
void expect_same_vertices(const TriangleMesh& ours, const TriangleMesh& vtk,
                          const std::string& what) {
  ASSERT_EQ(ours.positions.size(), vtk.positions.size()) << what;
  std::size_t reported = 0;
  for (std::size_t i = 0; i < ours.positions.size() && reported < 10; ++i) {
    const Vec3d a = ours.world_position(i);
    const Vec3d b = vtk.world_position(i);
    for (int k = 0; k < 3; ++k) {
      if (std::isnan(a[k]) && std::isnan(b[k])) continue;
      const double tolerance =
          0x1p-23 * (std::abs(b[k]) + std::abs(ours.origin[k]) + std::abs(vtk.origin[k])) + 1e-38;
      if (!(std::abs(a[k] - b[k]) <= tolerance)) {
        ADD_FAILURE() << what << ": vertex " << i << " axis " << k << ": ours " << a[k] << ", VTK "
                      << b[k];
        ++reported;
      }
    }
  }
}

TEST(PlyVsVtk, SameMeshesForEveryPlyFileAtHand) {
  const std::vector<std::string> files = ply_files();
  // CGAL's b9, colored_tetra and sphere, and the dragon sample, when they are installed.
  RecordProperty("files", static_cast<int>(files.size()));
  ASSERT_FALSE(files.empty()) << "no .ply files in " << SKETCH_CGAL_MESH_DIR << ", "
                              << SKETCH_TEST_DATA << " or " << SKETCH_SAMPLE_DIR;
  for (const std::string& path : files) {
    SCOPED_TRACE(path);
    const TriangleMesh ours = read_ply_file(path);
    const TriangleMesh vtk = read_with_vtk(path);
    EXPECT_EQ(ours.triangle_count(), vtk.triangle_count());
    EXPECT_TRUE(ours.triangles == vtk.triangles) << "the index triples differ";
    expect_same_vertices(ours, vtk, path);
  }
}

TEST(PlyVsVtk, DragonSampleIsRead) {
  const std::string path = std::string(SKETCH_SAMPLE_DIR) + "/dragon.ply";
  if (!fs::exists(path)) GTEST_SKIP() << path << " is not there";
  const TriangleMesh ours = read_ply_file(path);
  EXPECT_EQ(ours.positions.size(), 100250u);
  EXPECT_EQ(ours.triangle_count(), 202520u);
}

/// A binary little-endian PLY of one triangle with double x, y, z.
std::string double_triangle(const std::vector<Vec3d>& v) {
  std::string s =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\n"
      "property double y\nproperty double z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n";
  auto put = [&s](auto value) {
    char b[sizeof value];
    std::memcpy(b, &value, sizeof value);
    if (std::endian::native == std::endian::big) std::reverse(b, b + sizeof value);
    s.append(b, sizeof value);
  };
  for (const Vec3d& p : v) {
    put(p.x);
    put(p.y);
    put(p.z);
  }
  put(static_cast<unsigned char>(3));
  for (int i : {0, 1, 2})
    put(static_cast<std::int32_t>(i));
  return s;
}

TEST(PlyVsVtk, OursKeepsDoubleCoordinatesWhereVtkRoundsToFloat) {
  // A small triangle at UTM-like coordinates, centimetres apart.
  const std::vector<Vec3d> world = {{500000.0012345678, 4000000.0098765432, 100.0011},
                                    {500000.0112345678, 4000000.0012345678, 100.0022},
                                    {500000.0056789012, 4000000.0198765432, 99.9933}};
  const fs::path path = fs::temp_directory_path() / "sketch_ply_vs_vtk_double.ply";
  std::ofstream(path, std::ios::binary) << double_triangle(world);
  const TriangleMesh ours = read_ply_file(path.string());
  const TriangleMesh vtk = read_with_vtk(path.string());
  fs::remove(path);
  ASSERT_EQ(ours.positions.size(), 3u);
  ASSERT_EQ(vtk.positions.size(), 3u);
  EXPECT_EQ(ours.triangles, vtk.triangles);
  double ours_error = 0, vtk_error = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) {
      ours_error = std::max(ours_error, std::abs(ours.world_position(i)[k] - world[i][k]));
      vtk_error = std::max(vtk_error, std::abs(vtk.world_position(i)[k] - world[i][k]));
    }
  }
  EXPECT_LT(ours_error, 1e-9);
  // A float near 4000000 is a multiple of 0.25: VTK's points are off by millimetres or more,
  // and the triangle's shape is lost.
  EXPECT_GT(vtk_error, 1e-3);
}

TEST(PlyVsVtk, DegenerateFacesAndPolygonsNumberedLikeVtk) {
  // Faces of 3, 2, 0, 4, 1, 5 and 3 indices, an edge element after them, colours on both.
  const std::string ascii =
      "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\n"
      "property float z\nproperty uchar red\nelement face 7\n"
      "property list uchar int vertex_indices\nproperty uchar red\nelement edge 2\n"
      "property int vertex1\nproperty int vertex2\nend_header\n"
      "0 0 0 1\n1 0 0 2\n1 1 0 3\n0 1 0 4\n0.5 1.5 0 5\n-0.5 0.5 0.25 6\n"
      "3 0 1 2 9\n2 0 1 9\n0 9\n4 0 1 2 3 9\n1 4 9\n5 0 1 2 4 5 9\n3 5 4 3 9\n"
      "0 1\n2 3\n";
  const fs::path path = fs::temp_directory_path() / "sketch_ply_vs_vtk_degenerate.ply";
  std::ofstream(path, std::ios::binary) << ascii;
  const TriangleMesh ours = read_ply_file(path.string());
  const TriangleMesh vtk = read_with_vtk(path.string());
  fs::remove(path);
  EXPECT_EQ(ours.triangle_count(), 1u + 2u + 3u + 1u);
  EXPECT_EQ(ours.triangles, vtk.triangles);
  expect_same_vertices(ours, vtk, "degenerate faces");
}

}  // namespace
}  // namespace sketch
