// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/mesh/obj_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace sketch {
namespace {

using Tri = std::array<std::uint32_t, 3>;

TriangleMesh parse(const std::string& text) {
  std::istringstream in(text);
  return read_obj(in, "test.obj");
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const MeshFileError& e) {
    return e.what();
  }
  return "";
}

// The error message for `text` starts with "test.obj:LINE: " and contains `what`.
void expect_error(const std::string& text, int line, const std::string& what) {
  const std::string e = error_of(text);
  const std::string where = "test.obj:" + std::to_string(line) + ": ";
  EXPECT_EQ(e.substr(0, where.size()), where) << "for:\n" << text << "\ngot: " << e;
  EXPECT_NE(e.find(what), std::string::npos) << "for:\n" << text << "\ngot: " << e;
}

constexpr const char* kSquare = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

// Georeferenced coordinates are read in double. Positions are then stored as floats relative to
// a round origin (mesh.h), so a vertex comes back as origin + float(p - origin): within 1e-9 of
// that value, and within the float rounding of its offset (< 1e-7 here) of the file's value.
// Read in float instead, 4000000.987654321 would come back as 4000001.
TEST(ObjFile, KeepsDoublePrecision) {
  const Vec3d p[] = {{500000.123456789, 4000000.987654321, 100.5},
                     {500001.123456789, 4000000.987654321, 100.5},
                     {500000.123456789, 4000001.987654321, 101.5}};
  const TriangleMesh m = parse(
      "v 500000.123456789 4000000.987654321 100.5\n"
      "v 500001.123456789 4000000.987654321 100.5\n"
      "v 500000.123456789 4000001.987654321 101.5\n"
      "f 1 2 3\n");
  ASSERT_EQ(m.positions.size(), 3u);
  ASSERT_EQ(m.triangle_count(), 1u);
  EXPECT_NE(m.origin, (Vec3d{}));  // far from the world origin
  for (std::size_t i = 0; i < 3; ++i) {
    const Vec3d expected = m.origin + Vec3d(Vec3f(p[i] - m.origin));
    for (std::size_t c = 0; c < 3; ++c) {
      EXPECT_NEAR(m.world_position(i)[c], expected[c], 1e-9) << i << " " << c;
      EXPECT_NEAR(m.world_position(i)[c], p[i][c], 1e-7) << i << " " << c;
    }
  }
  // Offsets that floats hold exactly come back exactly.
  const TriangleMesh exact = parse("v 500000.125 4000000.9375 100.5\nv 500000.25 4000000.5 100\n");
  EXPECT_NEAR(exact.world_position(0).x, 500000.125, 1e-9);
  EXPECT_NEAR(exact.world_position(0).y, 4000000.9375, 1e-9);
  EXPECT_NEAR(exact.world_position(0).z, 100.5, 1e-9);
  EXPECT_NEAR(exact.world_position(1).y, 4000000.5, 1e-9);
}

TEST(ObjFile, AllCornerForms) {
  const std::string head = std::string(kSquare) + "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n";
  for (const char* face : {"f 1 2 3\n", "f 1/1 2/2 3/3\n", "f 1//1 2//1 3//1\n",
                           "f 1/1/1 2/2/1 3/3/1\n", "f 1/-3/-1 2/-2/-1 3/3/1\n"}) {
    SCOPED_TRACE(face);
    // Forms may also be mixed within a face (vtkOBJReader accepts that too).
    const TriangleMesh m = parse(head + face + "f 4/1 1//1 3\n");
    ASSERT_EQ(m.triangle_count(), 2u);
    EXPECT_EQ(m.triangles[0], (Tri{0, 1, 2}));
    EXPECT_EQ(m.triangles[1], (Tri{3, 0, 2}));
  }
}

TEST(ObjFile, NegativeIndicesCountBackFromTheLastVertexAbove) {
  const TriangleMesh m = parse(std::string(kSquare) +
                               "f -4 -3 -2\n"      // 1 2 3
                               "v 2 2 0\n"         // vertex 5
                               "f -1 -2 -5/1/1\n"  // 5 4 1
                               "f -1//2 4 -3\n");  // 5 4 3
  ASSERT_EQ(m.triangle_count(), 3u);
  EXPECT_EQ(m.triangles[0], (Tri{0, 1, 2}));
  EXPECT_EQ(m.triangles[1], (Tri{4, 3, 0}));
  EXPECT_EQ(m.triangles[2], (Tri{4, 3, 2}));
}

TEST(ObjFile, PolygonsAreFanTriangulatedInFileOrder) {
  const TriangleMesh m =
      parse(std::string(kSquare) + "v 0.5 0.5 1\nv 2 0 0\nf 1 2 3 4\nf 5 1 2\nf 1 2 6 3 4\n");
  ASSERT_EQ(m.triangle_count(), 6u);
  EXPECT_EQ(m.triangles[0], (Tri{0, 1, 2}));
  EXPECT_EQ(m.triangles[1], (Tri{0, 2, 3}));
  EXPECT_EQ(m.triangles[2], (Tri{4, 0, 1}));
  EXPECT_EQ(m.triangles[3], (Tri{0, 1, 5}));
  EXPECT_EQ(m.triangles[4], (Tri{0, 5, 2}));
  EXPECT_EQ(m.triangles[5], (Tri{0, 2, 3}));
}

TEST(ObjFile, FacesMayComeBeforeTheirVertices) {
  const TriangleMesh m = parse("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n");
  ASSERT_EQ(m.triangle_count(), 1u);
  EXPECT_EQ(m.triangles[0], (Tri{0, 1, 2}));
}

TEST(ObjFile, CommentsContinuationsCrlfAndSkippedStatements) {
  const TriangleMesh m = parse(
      "\xEF\xBB\xBF# exported by something\r\n"
      "mtllib scene.mtl\r\n"
      "o thing\r\n"
      "\r\n"
      "   \t\r\n"
      "v 0 0 0 # first\r\n"
      "v 1 0 0 1.0\r\n"        // w
      "v 1 1 0 0.5 0.2 1\r\n"  // colour
      "v \\\r\n"
      "  0 +1 0\r\n"  // a vertex spread over two lines
      "vt 0 0\r\nvn 0 0 1\r\nvp 0.5\r\ng side\r\ns 1\r\nusemtl red\r\n"
      "l 1 2 3\r\np 1\r\ncurv 0 1 1 2\r\nparm u 0 1\r\nend\r\nfo 1 2 3\r\n"
      "f 1 2 \\\r\n"
      "   3 \\  \r\n"  // blanks after the backslash
      "4\r\n"
      "# f 1 2 3 is only a comment \\\r\n"  // a comment does not continue
      "f 4 3 2#comment\r\n"
      "\tf\t1 3 4\t\r\n"
      "f 1 2 3 \\");  // the file ends inside a continued statement
  ASSERT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.world_position(3), (Vec3d{0, 1, 0}));
  ASSERT_EQ(m.triangle_count(), 5u);
  EXPECT_EQ(m.triangles[0], (Tri{0, 1, 2}));
  EXPECT_EQ(m.triangles[1], (Tri{0, 2, 3}));
  EXPECT_EQ(m.triangles[2], (Tri{3, 2, 1}));
  EXPECT_EQ(m.triangles[3], (Tri{0, 2, 3}));
  EXPECT_EQ(m.triangles[4], (Tri{0, 1, 2}));
}

TEST(ObjFile, NoVerticesOrFacesIsAnEmptyMesh) {
  for (const char* text : {"", "# nothing\n", "\n\n", "vt 0 0\nl 1 2\n", "v 1 2 3\n"}) {
    const TriangleMesh m = parse(text);
    EXPECT_EQ(m.triangle_count(), 0u);
  }
  EXPECT_EQ(parse("v 1 2 3\n").positions.size(), 1u);
}

TEST(ObjFile, NonFiniteVerticesAreKept) {
  const TriangleMesh m = parse("v nan 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n");
  ASSERT_EQ(m.positions.size(), 3u);
  EXPECT_TRUE(std::isnan(m.positions[0].x));
  EXPECT_TRUE(std::isinf(m.positions[1].y));
  EXPECT_EQ(validate_mesh(m).non_finite_vertices, 2u);
}

TEST(ObjFile, ErrorsNameTheFileTheLineAndTheProblem) {
  const std::string sq = kSquare;  // lines 1-4
  expect_error("v 0 0\n", 1, "a vertex needs 3 coordinates, found 2");
  expect_error("# c\nv\n", 2, "found 0");
  expect_error("v 0 0 x\n", 1, "malformed number 'x'");
  expect_error("v 0 0 1.5.2\n", 1, "malformed number '1.5.2'");
  expect_error("v 0 0 0 1 g\n", 1, "malformed number 'g'");
  expect_error("v 0,5 0 0\n", 1, "malformed number '0,5'");
  expect_error("v 1 2 3\nv 1 2 \\\n 3e39\n", 3, "coordinate '3e39' is too large");
  expect_error("v 1 -2e38 3\n", 1, "'-2e38'");
  expect_error(sq + "f 1 2 0\n", 5, "vertex index 0");
  expect_error(sq + "f 1 2 5\n", 5,
               "vertex index 5 is out of range: the file has 4 vertices "
               "(valid: 1..4)");
  expect_error(sq + "f 1 2 3\nf 1 2 \\\n 9\nf 1 2 7\n", 7,
               "vertex index 9 is out of range: the file has 4 vertices");
  expect_error("f 1 2 3\n", 1, "vertex index 3 is out of range: the file has no vertices");
  expect_error("f 1 2 3\nv 0 0 0\nf 1 1 1\n", 1, "the file has 1 vertex (valid: 1..1)");
  expect_error(sq + "f -1 -2 -5\n", 5,
               "vertex index -5 is out of range: the lines above define 4 vertices (valid "
               "negative indices: -4..-1)");
  expect_error("f -1 -2 -3\nv 0 0 0\n", 1, "the lines above define no vertices");
  expect_error(sq + "f 1 2\n", 5, "a face needs at least 3 vertices, found 2");
  expect_error(sq + "f\n", 5, "found 0");
  expect_error(sq + "f 1 2 3x\n", 5, "bad face corner '3x'");
  expect_error(sq + "f 1 2 3/\n", 5, "bad face corner '3/'");
  expect_error(sq + "f 1 2 3/1/\n", 5, "bad face corner '3/1/'");
  expect_error(sq + "f 1 2 3//\n", 5, "bad face corner '3//'");
  expect_error(sq + "f 1 2 /1/1\n", 5, "bad face corner '/1/1'");
  expect_error(sq + "f 1 2 3/1/1/1\n", 5, "bad face corner '3/1/1/1'");
  expect_error(sq + "f 1 2 3/0\n", 5, "texture index 0");
  expect_error(sq + "f 1 2 3//0\n", 5, "normal index 0");
  expect_error(sq + "f 1 2 1.5\n", 5, "bad face corner '1.5'");
  expect_error(sq + "f 1 2 99999999999999999999\n", 5, "bad face corner");
  expect_error(sq + "f 1 2 9999999999\n", 5, "vertex index 9999999999 is out of range");
  expect_error(sq + "f 1 2 " + std::string(100, '7') + "\n", 5, "...'");  // quoted short
  // CRLF files count lines the same way; continuation lines count as lines.
  expect_error("v 0 0 0\r\nv 1 \\\r\n 0 0\r\nv 0 x 0\r\n", 4, "malformed number 'x'");
  expect_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 \\\n2 \\\n\\\n 3 -4\n", 7, "vertex index -4");
  expect_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 \\\n3x\n", 5, "bad face corner '3x'");
  expect_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 \\\n", 4, "found 2");
}

TEST(ObjFile, FilesAndMissingFiles) {
  try {
    read_obj_file("/nonexistent/dir/mesh.obj");
    FAIL();
  } catch (const MeshFileError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/dir/mesh.obj: cannot open file");
  }
  const std::string path = ::testing::TempDir() + "obj_file_test.obj";
  {
    std::ofstream out(path, std::ios::binary);
    out << kSquare << "f 1 2 3 4\nf 1 2 x\n";
  }
  try {
    read_obj_file(path);
    FAIL();
  } catch (const MeshFileError& e) {
    EXPECT_EQ(std::string(e.what()).substr(0, path.size() + 4), path + ":6: ");
  }
  {
    std::ofstream out(path, std::ios::binary);
    out << kSquare << "f 1 2 3 4\n";
  }
  EXPECT_EQ(read_obj_file(path).triangle_count(), 2u);
  std::remove(path.c_str());
}

// Every prefix and many byte mutations of a small file either parse or throw MeshFileError,
// and never crash (run under the sanitizers to make this count).
TEST(ObjFile, PrefixesAndMutationsNeverCrash) {
  const std::string text =
      "# test\r\nv 0 0 0\nv 1 0 0 1\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\ng a\n"
      "f 1/1/1 2/1/1 3/1/1\nf -4//1 -2//1 -1//1\nf 1 2 \\\n 3 4\nl 1 2\n";
  auto check = [](const std::string& t) {
    try {
      const TriangleMesh m = parse(t);
      for (const auto& tri : m.triangles)
        for (std::uint32_t i : tri)
          ASSERT_LT(i, m.positions.size()) << t;
    } catch (const MeshFileError&) {
    }
  };
  for (std::size_t n = 0; n <= text.size(); ++n)
    check(text.substr(0, n));
  EXPECT_EQ(parse(text).triangle_count(), 4u);
  const char replacements[] = {'\0', ' ', '\n', '\\', '/', '-', '#', '0', '9', 'e', '.', '\r'};
  std::uint32_t seed = 12345;
  auto random = [&seed](std::uint32_t n) {
    seed = seed * 1664525u + 1013904223u;
    return (seed >> 8) % n;
  };
  for (std::size_t pos = 0; pos < text.size(); ++pos)
    for (char c : replacements) {
      std::string t = text;
      t[pos] = c;
      check(t);
    }
  for (int round = 0; round < 2000; ++round) {
    std::string t = text;
    for (int k = 0; k < 3; ++k) {
      const std::size_t pos = random(static_cast<std::uint32_t>(t.size()));
      switch (random(3)) {
        case 0:
          t[pos] = static_cast<char>(random(256));
          break;
        case 1:
          t.erase(pos, 1);
          break;
        default:
          t.insert(pos, 1, replacements[random(sizeof replacements)]);
      }
    }
    check(t);
  }
}

}  // namespace
}  // namespace sketch
