// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/mesh/stl_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "grid_mesh_files.h"
#include "stl_test_writer.h"

namespace sketch {
namespace {

using testing::ascii_stl;
using testing::binary_stl;
using testing::StlTriangle;
using Tri = std::array<std::uint32_t, 3>;

/// The unit cube's 12 triangles, each corner written out (as STL stores them).
std::vector<StlTriangle> cube_soup() {
  const Vec3f v[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                      {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int faces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                            {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  std::vector<StlTriangle> soup;
  for (const auto& f : faces)
    soup.push_back({v[f[0]], v[f[1]], v[f[2]]});
  return soup;
}

std::string error_of(const std::string& bytes) {
  try {
    read_stl_buffer(bytes, "test.stl");
  } catch (const MeshFileError& e) {
    return e.what();
  }
  return "";
}

/// The error for `bytes` starts with `start` and contains `what`.
void expect_error(const std::string& bytes, const std::string& start, const std::string& what) {
  const std::string e = error_of(bytes);
  EXPECT_EQ(e.substr(0, start.size()), start) << "got: " << e;
  EXPECT_NE(e.find(what), std::string::npos) << "got: " << e;
}

/// Whether `m` is `soup` with corners merged in order of first appearance.
void expect_merged(const TriangleMesh& m, const std::vector<StlTriangle>& soup) {
  std::vector<Vec3f> seen;
  std::vector<Tri> tris;
  for (const StlTriangle& t : soup) {
    Tri ids{};
    for (int j = 0; j < 3; ++j) {
      std::size_t k = 0;
      while (k < seen.size() && !(seen[k] == t[j]))
        ++k;
      if (k == seen.size()) seen.push_back(t[j]);
      ids[j] = static_cast<std::uint32_t>(k);
    }
    if (ids[0] != ids[1] && ids[1] != ids[2] && ids[0] != ids[2]) tris.push_back(ids);
  }
  ASSERT_EQ(m.positions.size(), seen.size());
  for (std::size_t i = 0; i < seen.size(); ++i)
    EXPECT_EQ(Vec3f(m.world_position(i)), seen[i]) << "vertex " << i;
  EXPECT_EQ(m.triangles, tris);
}

TEST(StlFile, BinaryAndAsciiGiveTheSameConnectedMesh) {
  const std::vector<StlTriangle> soup = cube_soup();
  const TriangleMesh binary = read_stl_buffer(binary_stl(soup), "cube.stl");
  EXPECT_EQ(binary.positions.size(), 8u);  // 36 corners, 8 distinct
  EXPECT_EQ(binary.triangle_count(), 12u);
  expect_merged(binary, soup);
  EXPECT_EQ(validate_mesh(binary).warning(), "");
  // Binary by its size even though the header starts with "solid", as many exporters write it.
  const TriangleMesh solid_header = read_stl_buffer(binary_stl(soup, "solid cube"), "cube.stl");
  EXPECT_EQ(solid_header.positions, binary.positions);
  EXPECT_EQ(solid_header.triangles, binary.triangles);
  // ASCII, with LF or CRLF line ends.
  for (const char* eol : {"\n", "\r\n"}) {
    const TriangleMesh ascii = read_stl_buffer(ascii_stl(soup, eol), "cube.stl");
    EXPECT_EQ(ascii.positions, binary.positions) << "eol " << (eol[1] ? "CRLF" : "LF");
    EXPECT_EQ(ascii.triangles, binary.triangles);
  }
}

TEST(StlFile, AsciiKeywordsAnyCaseAndSeveralSolids) {
  const std::vector<StlTriangle> soup = cube_soup();
  const std::vector<StlTriangle> first(soup.begin(), soup.begin() + 5);
  const std::vector<StlTriangle> second(soup.begin() + 5, soup.end());
  std::string text = ascii_stl(first, "\n", "one") + "\n  \n" + ascii_stl(second, "\r\n", "two");
  // Keywords in upper case, a colour line, tabs, no name after endsolid.
  const std::string upper =
      "SOLID Shouting\n\tCOLOR 1 0 0\nFACET NORMAL 0 0 -1\nOUTER LOOP\n"
      "VERTEX 0 0 0\nVERTEX 0 1 0\nVERTEX 1 1 0\nENDLOOP\nENDFACET\nENDSOLID\n";
  text += upper;
  const TriangleMesh m = read_stl_buffer(text, "two.stl");
  std::vector<StlTriangle> all = soup;
  all.push_back({Vec3f{0, 0, 0}, Vec3f{0, 1, 0}, Vec3f{1, 1, 0}});
  expect_merged(m, all);  // the solids share their vertices
  EXPECT_EQ(m.positions.size(), 8u);
  EXPECT_EQ(m.triangle_count(), 13u);
}

// Exact equality: 0 and -0 are one vertex, 1 and the next float are two; a triangle two of
// whose corners are one vertex is dropped (as VTK's reader drops it), later ones move up.
TEST(StlFile, MergesEqualCornersAndDropsCollapsedTriangles) {
  const float next = std::nextafter(1.0f, 2.0f);
  const std::vector<StlTriangle> soup = {
      {Vec3f{0, 0, 0}, Vec3f{1, 0, 0}, Vec3f{0, 1, 0}},
      {Vec3f{-0.0f, 0, -0.0f}, Vec3f{next, 0, 0}, Vec3f{0, 1, 0}},  // -0: vertex 0 again
      {Vec3f{1, 0, 0}, Vec3f{1, 0, 0}, Vec3f{0, 1, 0}},             // collapsed: dropped
      {Vec3f{1, 0, 0}, Vec3f{next, 0, 0}, Vec3f{0, 0, 1}}};
  for (const std::string& bytes : {binary_stl(soup), ascii_stl(soup)}) {
    const TriangleMesh m = read_stl_buffer(bytes, "merge.stl");
    ASSERT_EQ(m.positions.size(), 5u);
    EXPECT_EQ(m.triangles, (std::vector<Tri>{{0, 1, 2}, {0, 3, 2}, {1, 3, 4}}));
  }
}

// NaN corners are kept, each a vertex of its own (NaN equals nothing), so validate_mesh warns
// about them as it does for the other readers; their triangles stay (never hit).
TEST(StlFile, KeepsNanCornersForTheWarning) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<StlTriangle> soup = cube_soup();
  soup.push_back({Vec3f{nan, 0, 0}, Vec3f{nan, 0, 0}, Vec3f{0, 0, 0}});
  for (const std::string& bytes : {binary_stl(soup), ascii_stl(soup)}) {
    const TriangleMesh m = read_stl_buffer(bytes, "nan.stl");
    EXPECT_EQ(m.positions.size(), 10u);
    EXPECT_EQ(m.triangle_count(), 13u);
    const MeshReport r = validate_mesh(m);
    EXPECT_EQ(r.non_finite_vertices, 2u);
    EXPECT_EQ(r.unusable_triangles, 1u);
    EXPECT_NE(r.warning().find("2 vertices with NaN or infinite coordinates"), std::string::npos);
  }
}

TEST(StlFile, BinaryErrorsNameTheFileAndTheByte) {
  const std::vector<StlTriangle> soup = cube_soup();
  const std::string good = binary_stl(soup);
  expect_error("", "test.stl: file is empty", "");
  expect_error(good.substr(0, good.size() - 10), "test.stl: file ends at byte 674",
               "inside triangle 11 of 12");
  expect_error(good + "xx", "test.stl: byte 80: the triangle count says 12 triangles",
               "but the file has 686");
  expect_error(binary_stl(soup, "header", 13), "test.stl: file ends at byte 684",
               "inside triangle 12 of 13");
  // A "solid" header does not make a binary file ASCII: the count error is the binary one.
  expect_error(binary_stl(soup, "solid cube", 11), "test.stl: byte 80: the triangle count says 11",
               "");
  expect_error(good.substr(0, 50), "test.stl: file ends at byte 50 inside the 84-byte header", "");
  std::vector<StlTriangle> far = soup;
  far[3][2].y = std::ldexp(1.0f, 127);  // 1.70141183e+38, a float beyond kMaxCoordinate
  // Triangle 3's record starts at 84 + 150; its third corner's y after the normal and 2 corners.
  expect_error(binary_stl(far),
               "test.stl: byte 274: triangle 3 of 12, vertex 3: coordinate 1.70141183e+38",
               "beyond the largest coordinate magnitude allowed (1e+38)");
}

TEST(StlFile, AsciiErrorsNameTheFileAndTheLine) {
  const std::string facet = "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n";
  expect_error("solid a\n" + facet + "vertx 0 1 0\n",
               "test.stl:6: ", "expected 'vertex' (a facet has 3), found 'vertx'");
  expect_error("solid a\n" + facet + "vertex 0 one 0\n", "test.stl:6: ", "'one' is not a number");
  expect_error("solid a\n" + facet + "vertex 0 1\n",
               "test.stl:6: ", "a vertex needs 3 coordinates, found 2");
  expect_error("solid a\n" + facet + "vertex 0 1 0\nendloop\n",
               "test.stl:7: ", "the file ends where 'endfacet' was expected");
  expect_error("solid a\n" + facet + "vertex 0 1 0\nendloop\nendfacet\n",
               "test.stl:8: ", "the file ends where 'facet normal' or 'endsolid' was expected");
  expect_error("solid a\nfacet normal 0 0 1\nouter lop\n",
               "test.stl:3: ", "expected 'outer loop', found 'outer'");
  expect_error("solid a\nendsolid a\nsolid\nfacet\n", "test.stl:4: ", "'facet normal' or");
  expect_error("solid a\nendsolid a\ngarbage\n", "test.stl:3: ",
               "expected 'solid' or the end of the file after 'endsolid', found 'garbage'");
  expect_error("solid a\n" + facet + "vertex 0 1e39 0\n", "test.stl:6: ",
               "coordinate 1e39 is beyond the largest coordinate magnitude allowed (1e+38)");
  expect_error("solid a\n" + facet + "vertex 0 -1e400 0\n", "test.stl:6: ", "coordinate -1e400");
  // Neither ASCII (no "solid") nor binary (the size does not fit the count).
  expect_error("facet normal\n", "test.stl: file ends at byte 13 inside the 84-byte header",
               "does not start with 'solid'");
}

// ASCII coordinates are read in double: georeferenced ones keep their precision (the mesh is
// stored relative to a round origin, as with the other readers).
TEST(StlFile, AsciiKeepsDoublePrecision) {
  const std::string text =
      "solid utm\nfacet normal 0 0 1\nouter loop\nvertex 500000.123456789 4000000.987654321 100.5\n"
      "vertex 500001.123456789 4000000.987654321 100.5\n"
      "vertex 500000.123456789 4000001.987654321 101.5\nendloop\nendfacet\nendsolid utm\n";
  const TriangleMesh m = read_stl_buffer(text, "utm.stl");
  ASSERT_EQ(m.positions.size(), 3u);
  EXPECT_NE(m.origin, (Vec3d{}));
  EXPECT_NEAR(m.world_position(0).x, 500000.123456789, 1e-7);
  EXPECT_NEAR(m.world_position(1).y, 4000000.987654321, 1e-7);
  EXPECT_NEAR(m.world_position(2).z, 101.5, 1e-7);
}

TEST(StlFile, ReadsFiles) {
  const std::string path = ::testing::TempDir() + "sketch_stl_file_test.stl";
  const std::string bytes = binary_stl(cube_soup());
  testing::write_file(path, bytes);
  const TriangleMesh from_file = read_stl_file(path);
  const TriangleMesh from_buffer = read_stl_buffer(bytes, path);
  EXPECT_EQ(from_file.positions, from_buffer.positions);
  EXPECT_EQ(from_file.triangles, from_buffer.triangles);
  std::filesystem::remove(path);
  try {
    read_stl_file(path);
    ADD_FAILURE() << "no error for a missing file";
  } catch (const MeshFileError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot open file");
  }
  const std::string dir = ::testing::TempDir();
  EXPECT_THROW(read_stl_file(dir), MeshFileError);
}

}  // namespace
}  // namespace sketch
