// SPDX-License-Identifier: GPL-3.0-or-later
// Our OBJ reader checked against vtkOBJReader + to_triangle_mesh: the same triangles, numbered
// the same way (triangle k is the k-th triangle of the file's polygons, fan-triangulated).
//
// Differences from vtkOBJReader (VTK 9.1) found while writing this:
// - VTK reads `v` coordinates as float, so georeferenced coordinates lose precision there
//   (4000000.987654321 becomes 4000001); ours reads doubles (see GeoreferencedCoordinates).
// - Where a face's vt or vn indices differ from its vertex indices, VTK gives every face
//   corner a point of its own (duplicated points, different index triples); the triangle corner
//   positions are still the same, which is what those cases compare.
// - With such duplication, VTK drops every face without vn indices when other faces have them
//   (warning "Skipping poly N"), which renumbers the triangles after it; ours keeps every face
//   (see FacesWithoutNormalsAmongFacesWithNormals). Faces without vt are kept by VTK 9.1.
// - VTK continues a line ending in a backslash only in f/l/p statements and only before a bare
//   "\n": with CRLF endings it fails on the whole file; ours joins any statement, CRLF or not.
// - VTK rejects the whole file (empty output, an error message) for a face with fewer than 3
//   vertices; ours throws MeshFileError naming the line. VTK does not check malformed numbers
//   or index ranges; ours throws for those too (tests/unit/obj_file_test.cpp).
#include <gtest/gtest.h>
#include <unistd.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkOBJWriter.h>
#include <vtkObject.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/vtk_mesh_adapter.h"
#include "sketch/mesh/obj_file.h"

namespace sketch {
namespace {

namespace fs = std::filesystem;

/// A folder of its own for this test's files, removed afterwards.
class ObjVsVtk : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sketch_obj_vs_vtk_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream out(path, std::ios::binary);
    out << text;
    return path;
  }
  fs::path dir_;
};

TriangleMesh read_with_vtk(const std::string& path) {
  vtkNew<vtkOBJReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return app::to_triangle_mesh(reader->GetOutput());
}

/// Two world positions equal within float rounding (VTK keeps floats of the absolute
/// coordinates, ours floats relative to an origin).
bool close(const Vec3d& a, const Vec3d& b) {
  const double scale = std::max({1.0, std::abs(a.x), std::abs(a.y), std::abs(a.z)});
  const Vec3d d = a - b;
  return std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)}) <= 2.5e-7 * scale;
}

bool same_corners(const TriangleMesh& a, std::size_t ka, const TriangleMesh& b, std::size_t kb) {
  for (std::size_t j = 0; j < 3; ++j)
    if (!close(a.world_position(a.triangles[ka][j]), b.world_position(b.triangles[kb][j])))
      return false;
  return true;
}

enum class Indices { kSame, kDuplicatedByVtk };

/// Same triangle count and, triangle by triangle, the same corner positions; with kSame also
/// the same points and index triples.
void expect_same_triangles(const TriangleMesh& ours, const TriangleMesh& vtk, Indices indices) {
  ASSERT_EQ(ours.triangle_count(), vtk.triangle_count());
  if (indices == Indices::kSame) {
    ASSERT_EQ(ours.positions.size(), vtk.positions.size());
    EXPECT_TRUE(ours.triangles == vtk.triangles);
  } else {
    EXPECT_GT(vtk.positions.size(), ours.positions.size()) << "VTK no longer duplicates points?";
  }
  std::size_t bad = 0;
  for (std::size_t k = 0; k < ours.triangle_count(); ++k) {
    if (same_corners(ours, k, vtk, k)) continue;
    if (++bad <= 5) ADD_FAILURE() << "triangle " << k << " has different corners";
  }
  EXPECT_EQ(bad, 0u);
}

TEST_F(ObjVsVtk, Polygons) {
  // Triangles, quads and n-gons, comments, blank lines, CRLF, a continued face, a face before
  // the vertices it uses, w and colour values after x y z.
  const std::string path = write("polygons.obj",
                                 "# polygons\r\n"
                                 "f 1 2 3\r\n"
                                 "v 0 0 0\r\n"
                                 "v 1 0 0 1\r\n"
                                 "v 1 1 0 0.2 0.4 0.6\r\n"
                                 "v 0 1 0\r\n"
                                 "\r\n"
                                 "v 0.5 1.5 0.25\r\n"
                                 "v -0.5 0.5 0.125\r\n"
                                 "v 2 0.5 -1\r\n"
                                 "f 1 2 3 4\r\n"
                                 "# a comment between faces\r\n"
                                 "f 4 3 5 6 1\r\n"
                                 "f 2 7 3\r\n"
                                 "f 7 2 1 6 5 3\r\n"
                                 "f 1 3 \\\n"
                                 "  5 6\n"
                                 "f 1 2 7\n");
  const TriangleMesh ours = read_obj_file(path);
  EXPECT_EQ(ours.triangle_count(), 1u + 2 + 3 + 1 + 4 + 2 + 1);
  expect_same_triangles(ours, read_with_vtk(path), Indices::kSame);
}

TEST_F(ObjVsVtk, TextureAndNormalIndices) {
  // vt and vn indices unlike the vertex indices make VTK duplicate points per face corner.
  const std::string path = write("textured.obj",
                                 "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 1\n"
                                 "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\n"
                                 "vn 0 0 1\nvn 0 0 -1\nvn 1 0 0\n"
                                 "f 1/4/1 2/3/1 3/2/1 4/1/1\n"
                                 "f 5/5/3 1/1/3 2/2/3\n"
                                 "f 5//2 2//2 3//2\n"
                                 "f 3/1/1 4/2/2 5/3/3 1/4/1\n"
                                 "f 4//3 5//3 1//3\n");
  const TriangleMesh ours = read_obj_file(path);
  EXPECT_EQ(ours.positions.size(), 5u);
  EXPECT_EQ(ours.triangle_count(), 2u + 1 + 1 + 2 + 1);
  expect_same_triangles(ours, read_with_vtk(path), Indices::kDuplicatedByVtk);
}

TEST_F(ObjVsVtk, MatchingTextureAndNormalIndices) {
  // vt and vn indices equal to the vertex indices: VTK keeps the points as they are.
  const std::string path = write("matching.obj",
                                 "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                 "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                 "vn 0 0 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\n"
                                 "f 1/1/1 2/2/2 3/3/3 4/4/4\nf 1/1/1 3/3/3 2/2/2\n");
  const TriangleMesh ours = read_obj_file(path);
  EXPECT_EQ(ours.triangle_count(), 3u);
  expect_same_triangles(ours, read_with_vtk(path), Indices::kSame);
}

TEST_F(ObjVsVtk, NegativeIndices) {
  const std::string path = write("negative.obj",
                                 "v 0 0 0\nv 1 0 0\nv 1 1 0\n"
                                 "f -3 -2 -1\n"
                                 "v 0 1 0\nv 0.5 0.5 1\n"
                                 "f -5 -3 -2 -1\n"
                                 "f 1 -1 -4\n"
                                 "v 2 2 2\n"
                                 "f -1 -2 -3 -4 -5 -6\n");
  const TriangleMesh ours = read_obj_file(path);
  EXPECT_EQ(ours.triangle_count(), 1u + 2 + 1 + 4);
  expect_same_triangles(ours, read_with_vtk(path), Indices::kSame);
}

TEST_F(ObjVsVtk, NegativeTextureAndNormalIndices) {
  const std::string path = write("negative_vt_vn.obj",
                                 "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n"
                                 "f -3/-1/-1 -2/-2/-1 -1/-3/-1\n"
                                 "v 0 1 0\nvt 0 1\nvn 0 0 -1\n"
                                 "f -4/-1/-2 -2/-2/-1 -1/-4/-2\n");
  const TriangleMesh ours = read_obj_file(path);
  EXPECT_EQ(ours.triangle_count(), 2u);
  expect_same_triangles(ours, read_with_vtk(path), Indices::kDuplicatedByVtk);
}

TEST_F(ObjVsVtk, GroupsMaterialsAndPolylines) {
  // Objects, groups, smoothing groups and materials change nothing; `l` and `p` are not
  // surfaces (VTK makes line and vertex cells of them, which to_triangle_mesh ignores).
  const std::string path = write("groups.obj",
                                 "mtllib scene.mtl\n"
                                 "o first\n"
                                 "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\n"
                                 "g side\nusemtl red\ns 1\n"
                                 "f 1 2 3 4\n"
                                 "l 1 2 3 4 1\n"
                                 "g top bottom\nusemtl blue\ns off\n"
                                 "f 1 5 6 2\n"
                                 "p 5 6\n"
                                 "o second\nusemtl red\n"
                                 "f 2 6 3\n"
                                 "l 5 6\n");
  const TriangleMesh ours = read_obj_file(path);
  EXPECT_EQ(ours.triangle_count(), 5u);
  expect_same_triangles(ours, read_with_vtk(path), Indices::kSame);
}

TEST_F(ObjVsVtk, GeoreferencedCoordinates) {
  const std::string path = write("georef.obj",
                                 "v 500000.123456789 4000000.987654321 100.5\n"
                                 "v 500010.123456789 4000000.987654321 100.5\n"
                                 "v 500000.123456789 4000010.987654321 101.5\n"
                                 "v 500010.5 4000010.25 99.75\n"
                                 "f 1 2 4 3\n");
  const TriangleMesh ours = read_obj_file(path);
  const TriangleMesh vtk = read_with_vtk(path);
  expect_same_triangles(ours, vtk, Indices::kSame);
  // VTK 9.1 reads floats: 4000000.987654321 is 4000001 there. Ours keeps the double to within
  // the float rounding of its offset from the mesh origin.
  EXPECT_NEAR(vtk.world_position(0).y, 4000001.0, 1e-9);
  EXPECT_NEAR(ours.world_position(0).y, 4000000.987654321, 1e-6);
  EXPECT_NEAR(ours.world_position(3).x, 500010.5, 1e-9);
}

TEST_F(ObjVsVtk, FacesWithoutNormalsAmongFacesWithNormals) {
  // VTK 9.1 drops the faces without vn here ("Skipping poly"); ours keeps them all. Whatever
  // VTK keeps must be our triangles in the same order.
  const std::string path = write("mixed_normals.obj",
                                 "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\n"
                                 "f 1 2 3\nf 1//1 2//1 3//1 4//1\nf 1 3 4\nf 4//1 1//1 2//1\n");
  const TriangleMesh ours = read_obj_file(path);
  EXPECT_EQ(ours.triangle_count(), 1u + 2 + 1 + 1);
  vtkObject::GlobalWarningDisplayOff();
  const TriangleMesh vtk = read_with_vtk(path);
  vtkObject::GlobalWarningDisplayOn();
  std::size_t k = 0;
  for (std::size_t kv = 0; kv < vtk.triangle_count(); ++kv, ++k) {
    while (k < ours.triangle_count() && !same_corners(ours, k, vtk, kv))
      ++k;
    ASSERT_LT(k, ours.triangle_count()) << "VTK triangle " << kv << " is not one of ours";
  }
}

TEST_F(ObjVsVtk, DragonWrittenByVtk) {
  vtkNew<vtkPLYReader> ply;
  ply->SetFileName(SKETCH_SAMPLE_DIR "/dragon.ply");
  ply->Update();
  ASSERT_GT(ply->GetOutput()->GetNumberOfPolys(), 0);
  const std::string path = (dir_ / "dragon.obj").string();
  vtkNew<vtkOBJWriter> writer;
  writer->SetInputConnection(ply->GetOutputPort());
  writer->SetFileName(path.c_str());
  writer->Write();

  const TriangleMesh ours = read_obj_file(path);
  const TriangleMesh vtk = read_with_vtk(path);
  EXPECT_EQ(ours.triangle_count(), 202520u);
  expect_same_triangles(ours, vtk, Indices::kSame);
  // The writer's shortest round-trip numbers give back the PLY's floats.
  const TriangleMesh from_ply = app::to_triangle_mesh(ply->GetOutput());
  ASSERT_EQ(ours.positions.size(), from_ply.positions.size());
  EXPECT_TRUE(ours.triangles == from_ply.triangles);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < ours.positions.size(); ++i)
    differ += !close(ours.world_position(i), from_ply.world_position(i));
  EXPECT_EQ(differ, 0u);
}

}  // namespace
}  // namespace sketch
