// SPDX-License-Identifier: GPL-3.0-or-later
// Our STL reader against vtkSTLReader (default settings: points merged): the same vertices in
// the same order and the same triangles, for the STL files the project has at hand and for
// written ones (binary with a "solid" header, ASCII, collapsed triangles, -0).
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../unit/stl_test_writer.h"
#include "sketch/mesh/ply_file.h"
#include "sketch/mesh/stl_file.h"

namespace sketch {
namespace {

namespace fs = std::filesystem;

/// What vtkSTLReader gives: its points (float) and triangles, as they are.
struct VtkStl {
  std::vector<Vec3f> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

VtkStl read_with_vtk(const std::string& path) {
  vtkNew<vtkSTLReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  VtkStl out;
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i) {
    double p[3];
    poly->GetPoint(i, p);
    out.points.push_back(Vec3f(Vec3d{p[0], p[1], p[2]}));
  }
  vtkCellArray* polys = poly->GetPolys();
  const vtkIdType* ids = nullptr;
  vtkIdType n = 0;
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);) {
    EXPECT_EQ(n, 3);
    out.triangles.push_back({std::uint32_t(ids[0]), std::uint32_t(ids[1]), std::uint32_t(ids[2])});
  }
  return out;
}

void expect_same_as_vtk(const std::string& path) {
  const VtkStl vtk = read_with_vtk(path);
  const TriangleMesh ours = read_stl_file(path);
  ASSERT_GT(vtk.triangles.size(), 0u) << path;
  ASSERT_EQ(ours.positions.size(), vtk.points.size()) << path;
  ASSERT_EQ(ours.triangles.size(), vtk.triangles.size()) << path;
  EXPECT_EQ(ours.triangles, vtk.triangles) << path;
  std::size_t differ = 0;
  for (std::size_t i = 0; i < vtk.points.size(); ++i)
    if (!(Vec3f(ours.world_position(i)) == vtk.points[i])) ++differ;
  EXPECT_EQ(differ, 0u) << path << ": vertices placed differently";
}

std::string write(const std::string& name, const std::string& bytes) {
  const std::string path = ::testing::TempDir() + "sketch_stl_vs_vtk_" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

TEST(StlVsVtk, TheProjectsStlFiles) {
  int files = 0;
  std::error_code ec;
  if (fs::is_directory(SKETCH_CGAL_MESH_DIR, ec))
    for (const auto& entry : fs::recursive_directory_iterator(SKETCH_CGAL_MESH_DIR, ec))
      if (entry.is_regular_file() && entry.path().extension() == ".stl") {
        expect_same_as_vtk(entry.path().string());
        ++files;
      }
  if (files == 0) GTEST_SKIP() << "no STL files under " << SKETCH_CGAL_MESH_DIR;
}

// The sample dragon as a triangle soup, binary (its header starting with "solid") and ASCII.
TEST(StlVsVtk, TheSampleDragonAsSoup) {
  const std::string ply = std::string(SKETCH_SAMPLE_DIR) + "/dragon.ply";
  if (!fs::exists(ply)) GTEST_SKIP() << ply << " is missing";
  const auto soup = testing::stl_soup(read_ply_file(ply));
  const std::string binary = write("dragon.stl", testing::binary_stl(soup, "solid dragon"));
  expect_same_as_vtk(binary);
  expect_same_as_vtk(write("dragon_ascii.stl", testing::ascii_stl(soup, "\r\n")));
  fs::remove(binary);
  fs::remove(::testing::TempDir() + "sketch_stl_vs_vtk_dragon_ascii.stl");
}

// Collapsed triangles are dropped and -0 is 0, as in VTK's reader.
TEST(StlVsVtk, CollapsedTrianglesAndSignedZeros) {
  const std::vector<testing::StlTriangle> soup = {
      {Vec3f{0, 0, 0}, Vec3f{1, 0, 0}, Vec3f{0, 1, 0}},
      {Vec3f{1, 0, 0}, Vec3f{1, 0, 0}, Vec3f{0, 1, 0}},
      {Vec3f{-0.0f, 0, 0}, Vec3f{0, -0.0f, 1}, Vec3f{0, 1, 0}},
      {Vec3f{0, 1, 0}, Vec3f{0, 0, 1}, Vec3f{1, 1, 1}}};
  expect_same_as_vtk(write("collapsed.stl", testing::binary_stl(soup)));
  expect_same_as_vtk(write("collapsed_ascii.stl", testing::ascii_stl(soup)));
}

}  // namespace
}  // namespace sketch
