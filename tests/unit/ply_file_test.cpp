// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/mesh/ply_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "ply_test_writer.h"

namespace sketch {
namespace {

using namespace ply_test;

using Triangles = std::vector<std::array<std::uint32_t, 3>>;

void expect_same(const TriangleMesh& a, const TriangleMesh& b) {
  EXPECT_EQ(a.origin, b.origin);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.triangles, b.triangles);
}

/// The message of the MeshFileError that reading `bytes` throws ("" if none).
std::string error_of(const std::string& bytes, const std::string& name = "bad.ply") {
  try {
    read_ply_buffer(bytes, name);
  } catch (const MeshFileError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no MeshFileError for " << name;
  return "";
}

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "'" << (text) << "'"

// ---- What is read

TEST(PlyFile, TheThreeEncodingsGiveTheSameMesh) {
  const TriangleMesh ascii = read_ply_buffer(make_ply(cube(), Encoding::kAscii), "a.ply");
  const TriangleMesh little = read_ply_buffer(make_ply(cube(), Encoding::kLittle), "l.ply");
  const TriangleMesh big = read_ply_buffer(make_ply(cube(), Encoding::kBig), "b.ply");
  ASSERT_EQ(ascii.positions.size(), 8u);
  ASSERT_EQ(ascii.triangle_count(), 12u);
  EXPECT_EQ(ascii.world_position(6), (Vec3d{1, 1, 1}));
  EXPECT_EQ(ascii.triangles[0], (std::array<std::uint32_t, 3>{0, 3, 2}));
  EXPECT_EQ(ascii.triangles[1], (std::array<std::uint32_t, 3>{0, 2, 1}));
  expect_same(ascii, little);
  expect_same(ascii, big);
}

TEST(PlyFile, SameMeshForAllEncodingsWithOddValues) {
  // Values that are not short decimals: ASCII written with 17 digits reads back the same.
  const auto elements = std::vector<TestElement>{
      vertices({{0.1, -2.7, 1e-3}, {3.14159, 2.71828, -1e5}, {1.0 / 3, 2.0 / 3, 7e-40}}),
      faces({{3, 0, 1, 2}})};
  const TriangleMesh ascii = read_ply_buffer(make_ply(elements, Encoding::kAscii), "a.ply");
  expect_same(ascii, read_ply_buffer(make_ply(elements, Encoding::kLittle), "l.ply"));
  expect_same(ascii, read_ply_buffer(make_ply(elements, Encoding::kBig), "b.ply"));
}

TEST(PlyFile, DoublePropertiesKeepTheirPrecision) {
  // A scan at UTM-like coordinates: a float there is off by up to 0.25 (4000000.987654321 reads
  // as 4000001), but the mesh stores floats relative to an origin near it, so each vertex is
  // off by no more than float rounding of its offset from that origin.
  const std::vector<std::vector<double>> xyz = {{500000.123456789, 4000000.987654321, 130.5},
                                                {500010.000000001, 4000000.5, 131.25},
                                                {500000.75, 4000012.123456789, 129.0}};
  EXPECT_GT(std::abs(double(float(4000000.987654321)) - 4000000.987654321), 0.01);
  // The same mesh from every encoding, and with a list among the vertex properties (which
  // takes the general binary path rather than the fixed-layout one).
  const TriangleMesh ascii = read_ply_buffer(
      make_ply({vertices(xyz, "double"), faces({{3, 0, 1, 2}})}, Encoding::kAscii), "utm");
  TestElement with_list = vertices(xyz, "double");
  with_list.props.insert(with_list.props.begin() + 1, {"float", "uv", "uchar"});
  for (auto& item : with_list.items)
    item.insert(item.begin() + 1, {2, 0.5, 0.25});
  for (Encoding enc : kEncodings)
    expect_same(ascii, read_ply_buffer(make_ply({with_list, faces({{3, 0, 1, 2}})}, enc), "uv"));
  for (Encoding enc : kEncodings) {
    const TriangleMesh m =
        read_ply_buffer(make_ply({vertices(xyz, "double"), faces({{3, 0, 1, 2}})}, enc), "utm");
    expect_same(ascii, m);
    ASSERT_EQ(m.positions.size(), 3u);
    EXPECT_NE(m.origin, (Vec3d{0, 0, 0})) << encoding_name(enc);
    for (std::size_t i = 0; i < 3; ++i)
      for (int a = 0; a < 3; ++a) {
        const double offset = std::abs(xyz[i][a] - m.origin[a]);
        EXPECT_LE(std::abs(m.world_position(i)[a] - xyz[i][a]), offset * 0x1p-24)
            << encoding_name(enc) << " " << i;
        EXPECT_NEAR(m.world_position(i)[a], xyz[i][a], 1e-6);
      }
  }
  // Vertices a few 1e-4 apart near (500000, 4000000, 100): their offsets from that origin are
  // small, and they come back within 1e-9, where a float is off by up to 0.25.
  const std::vector<std::vector<double>> near = {{500000.000123456789, 4000000.000987654321, 100.0},
                                                 {500000.000456789012, 4000000.0, 100.000111},
                                                 {499999.999876543210, 3999999.999777, 99.999}};
  for (Encoding enc : kEncodings) {
    const TriangleMesh m =
        read_ply_buffer(make_ply({vertices(near, "double"), faces({{3, 0, 1, 2}})}, enc), "utm");
    EXPECT_EQ(m.origin, (Vec3d{500000, 4000000, 100}));
    for (std::size_t i = 0; i < 3; ++i)
      for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(m.world_position(i)[a], near[i][a], 1e-9) << encoding_name(enc) << " " << i;
  }
}

TEST(PlyFile, PolygonsAreFanTriangulatedInFileOrder) {
  const auto elements = std::vector<TestElement>{
      vertices({{0, 0, 0}, {1, 0, 0}, {2, 1, 0}, {1, 2, 0}, {0, 1, 0}, {5, 5, 5}}),
      faces({{3, 5, 4, 3},
             {5, 0, 1, 2, 3, 4},
             {0},
             {1, 2},
             {2, 2, 3},  // fewer than 3 indices: no triangle, as in VTK's to_triangle_mesh
             {4, 4, 3, 2, 1}})};
  const Triangles expected = {{5, 4, 3}, {0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {4, 3, 2}, {4, 2, 1}};
  for (Encoding enc : kEncodings)
    EXPECT_EQ(read_ply_buffer(make_ply(elements, enc), "fan.ply").triangles, expected)
        << encoding_name(enc);
}

TEST(PlyFile, SkipsOtherPropertiesAndElements) {
  const std::vector<TestElement> elements = {
      {"camera",
       {{"double", "focal"}, {"float", "x"}, {"uchar", "id"}},
       {{35.5, 3, 1}, {50, 4, 2}}},
      {"material",
       {{"uchar", "red"}, {"float", "shine"}, {"int", "ids", "ushort"}},
       {{255, 0.5, 2, 7, 8}, {1, 1.5, 0}}},
      {"vertex",
       {{"float", "nx"},
        {"double", "x"},
        {"uchar", "red"},
        {"float", "uv", "uchar"},
        {"short", "y"},
        {"float", "confidence"},
        {"int", "z"},
        {"int", "tags", "int"}},
       {{0.1, 1.5, 10, 2, 0.25, 0.75, 2, 0.9, 3, 0},
        {0.2, -4.25, 20, 0, 5, 0.8, -6, 3, 1, 2, 3},
        {0.3, 7, 30, 1, 9.5, 8, 1, 9, 1, 4}}},
      {"sensor", {{"short", "gain"}, {"ushort", "x"}}, {{-3, 9}}},
      {"face",
       {{"uchar", "flags"},
        {"uint", "vertex_index", "uint"},
        {"float", "texcoord", "uchar"},
        {"uchar", "red"}},
       {{1, 3, 0, 1, 2, 2, 0.5, 0.5, 9}, {2, 3, 2, 1, 0, 0, 8}}},
      {"edge",
       {{"int", "vertex1"}, {"int", "vertex2"}, {"int", "path", "uchar"}},
       {{0, 1, 2, 0, 1}, {1, 2, 0}}}};
  const TriangleMesh ascii = read_ply_buffer(make_ply(elements, Encoding::kAscii), "skip.ply");
  ASSERT_EQ(ascii.positions.size(), 3u);
  EXPECT_EQ(ascii.world_position(0), (Vec3d{1.5, 2, 3}));
  EXPECT_EQ(ascii.world_position(1), (Vec3d{-4.25, 5, -6}));
  EXPECT_EQ(ascii.world_position(2), (Vec3d{7, 8, 9}));
  EXPECT_EQ(ascii.triangles, (Triangles{{0, 1, 2}, {2, 1, 0}}));
  expect_same(ascii, read_ply_buffer(make_ply(elements, Encoding::kLittle), "skip.ply"));
  expect_same(ascii, read_ply_buffer(make_ply(elements, Encoding::kBig), "skip.ply"));
}

TEST(PlyFile, AnyIntegerTypeForCountsAndIndices) {
  const char* types[] = {"char", "uchar", "short", "ushort", "int",   "uint",
                         "int8", "uint8", "int16", "uint16", "int32", "uint32"};
  const auto v = vertices({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  for (const char* count : types) {
    for (const char* index : types) {
      for (Encoding enc : kEncodings) {
        const TriangleMesh m = read_ply_buffer(
            make_ply({v, faces({{4, 0, 1, 2, 3}, {3, 3, 2, 1}}, count, index)}, enc), "types");
        EXPECT_EQ(m.triangles, (Triangles{{0, 1, 2}, {0, 2, 3}, {3, 2, 1}}))
            << count << " " << index << " " << encoding_name(enc);
      }
    }
  }
}

TEST(PlyFile, AnyNumericTypeForCoordinates) {
  for (const char* type :
       {"char", "uchar", "short", "ushort", "int", "uint", "float", "double", "int8", "uint8",
        "int16", "uint16", "int32", "uint32", "float32", "float64"}) {
    for (Encoding enc : kEncodings) {
      const TriangleMesh m = read_ply_buffer(
          make_ply({vertices({{1, 2, 3}, {100, 120, 7}, {0, 0, 0}}, type), faces({{3, 0, 1, 2}})},
                   enc),
          "coords");
      ASSERT_EQ(m.positions.size(), 3u);
      EXPECT_EQ(m.world_position(1), (Vec3d{100, 120, 7})) << type << " " << encoding_name(enc);
    }
  }
}

TEST(PlyFile, LargeIndicesAndManyVertexTypesTogether) {
  // uint indices above 2^31 would be negative as int: here they are just out of range.
  std::string bytes = make_ply({vertices({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}),
                                faces({{3, 0, 1, 3000000000.0}}, "uchar", "uint")},
                               Encoding::kLittle);
  EXPECT_CONTAINS(error_of(bytes), "vertex index 3000000000 is out of range");
}

TEST(PlyFile, CarriageReturnsAndBlankHeaderLines) {
  for (Encoding enc : kEncodings) {
    std::string h = header(cube(), enc, "\r\n");
    h.insert(h.find("comment"), "\r\nobj_info made by hand\r\n");
    std::string b = body(cube(), enc);
    if (enc == Encoding::kAscii) {
      std::string crlf;
      for (char c : b)
        crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
      b = crlf;
    }
    expect_same(read_ply_buffer(h + b, "crlf.ply"), read_ply_buffer(make_ply(cube(), enc), "lf"));
  }
}

TEST(PlyFile, VertexOnlyFileHasNoTriangles) {
  for (Encoding enc : kEncodings) {
    const TriangleMesh m = read_ply_buffer(make_ply({vertices({{1, 2, 3}})}, enc), "points.ply");
    EXPECT_EQ(m.positions.size(), 1u);
    EXPECT_EQ(m.triangle_count(), 0u);
  }
  const TriangleMesh empty =
      read_ply_buffer(make_ply({vertices({}), faces({})}, Encoding::kBig), "empty.ply");
  EXPECT_EQ(empty.positions.size(), 0u);
  EXPECT_EQ(empty.triangle_count(), 0u);
}

TEST(PlyFile, NanAndInfinityAreKept) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  // Far from the origin, so that the origin (chosen from the finite vertices alone) matters.
  const auto far = std::vector<TestElement>{
      vertices({{1e6, 2e6, 5}, {nan, 2e6, 5}, {1e6 + 1, inf, 5}, {1e6 + 3, 2e6 + 2, 5}}, "double"),
      faces({{3, 0, 1, 2}, {3, 0, 2, 3}})};
  const TriangleMesh ascii = read_ply_buffer(make_ply(far, Encoding::kAscii), "far.ply");
  EXPECT_EQ(ascii.origin, (Vec3d{1000002, 2000001, 5}));
  EXPECT_TRUE(std::isnan(ascii.positions[1].x));
  EXPECT_EQ(ascii.world_position(3), (Vec3d{1e6 + 3, 2e6 + 2, 5}));
  for (Encoding enc : {Encoding::kLittle, Encoding::kBig}) {
    const TriangleMesh m = read_ply_buffer(make_ply(far, enc), "far.ply");
    EXPECT_EQ(m.origin, ascii.origin);
    EXPECT_TRUE(std::isnan(m.positions[1].x));
    EXPECT_EQ(m.positions[2].y, std::numeric_limits<float>::infinity());
    EXPECT_EQ(m.positions[3], ascii.positions[3]);
  }
  for (Encoding enc : kEncodings) {
    std::string bytes =
        make_ply({vertices({{0, 0, 0}, {nan, 1, 2}, {1, -inf, 0}}), faces({{3, 0, 1, 2}})}, enc);
    const TriangleMesh m = read_ply_buffer(bytes, "nan.ply");
    ASSERT_EQ(m.positions.size(), 3u);
    EXPECT_TRUE(std::isnan(m.positions[1].x)) << encoding_name(enc);
    EXPECT_EQ(m.positions[2].y, -std::numeric_limits<float>::infinity());
    EXPECT_EQ(m.triangle_count(), 1u);
  }
}

TEST(PlyFile, StreamAndFileReadersMatchTheBuffer) {
  const std::string bytes = make_ply(cube(), Encoding::kLittle);
  const TriangleMesh buffer = read_ply_buffer(bytes, "cube.ply");
  std::istringstream in(bytes);
  expect_same(buffer, read_ply(in, "cube.ply"));
  const auto path = std::filesystem::temp_directory_path() / "sketch_ply_file_test_cube.ply";
  std::ofstream(path, std::ios::binary) << bytes;
  expect_same(buffer, read_ply_file(path.string()));
  std::filesystem::remove(path);
  try {
    read_ply_file(path.string());
    ADD_FAILURE() << "no error for a missing file";
  } catch (const MeshFileError& e) {
    EXPECT_CONTAINS(e.what(), path.string());
    EXPECT_CONTAINS(e.what(), "cannot open");
  }
}

// ---- Errors

TEST(PlyFileErrors, HeaderProblems) {
  const std::string good = make_ply(cube(), Encoding::kAscii);
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  EXPECT_CONTAINS(error_of(""), "bad.ply:1: empty file");
  EXPECT_CONTAINS(error_of(replaced("ply\n", "PLY\n")), "bad.ply:1: not a PLY file");
  EXPECT_CONTAINS(error_of("solid cube\nfacet normal 0 0 1\n"), "bad.ply:1: not a PLY file");
  EXPECT_CONTAINS(error_of(replaced("format ascii 1.0\n", "")), "bad.ply:3: element line before");
  EXPECT_CONTAINS(error_of(replaced("ascii", "binary")), "bad.ply:2: unknown format 'binary'");
  EXPECT_CONTAINS(error_of(replaced("ascii 1.0", "ascii 2.0")),
                  "bad.ply:2: unsupported PLY version");
  EXPECT_CONTAINS(error_of(replaced("property float y", "property float128 y")),
                  "bad.ply:6: unknown property type 'float128'");
  EXPECT_CONTAINS(error_of(replaced("property float y\n", "")),
                  "bad.ply:4: the vertex element has no 'y' property");
  EXPECT_CONTAINS(error_of(replaced("property float z", "property list uchar float z")),
                  "bad.ply:7: vertex property 'z' is a list");
  EXPECT_CONTAINS(error_of(replaced("vertex_indices", "corners")),
                  "bad.ply:8: the face element has no 'vertex_indices'");
  EXPECT_CONTAINS(
      error_of(replaced("property list uchar int vertex_indices", "property int vertex_indices")),
      "bad.ply:9: face property 'vertex_indices' is not a list");
  EXPECT_CONTAINS(error_of(replaced("uchar int vertex_indices", "uchar float vertex_indices")),
                  "bad.ply:9: vertex indices of type 'float'");
  EXPECT_CONTAINS(error_of(replaced("uchar int vertex_indices", "double int vertex_indices")),
                  "bad.ply:9: list count type 'double' is not an integer type");
  EXPECT_CONTAINS(error_of(replaced("element vertex 8", "element vertex -8")),
                  "bad.ply:4: element count '-8' is not a non-negative");
  EXPECT_CONTAINS(error_of(replaced("element vertex 8", "element points 8")),
                  "no 'vertex' element");
  EXPECT_CONTAINS(error_of(replaced("comment", "remark")), "bad.ply:3: unexpected header line");
  EXPECT_CONTAINS(error_of(replaced("end_header\n", "")),
                  "bad.ply:10: unexpected header line '0 0 0'");
  EXPECT_CONTAINS(error_of(good.substr(0, good.find("end_header") - 5)),
                  "file ends inside the header");
}

TEST(PlyFileErrors, CountsTooLargeForTheFileAreRefusedBeforeAllocating) {
  for (Encoding enc : kEncodings) {
    std::string s = make_ply(cube(), enc);
    s.replace(s.find("element vertex 8"), 16, "element vertex 4000000000");
    EXPECT_CONTAINS(error_of(s), "bad.ply:4: element 'vertex' declares 4000000000 items");
    s = make_ply(cube(), enc);
    s.replace(s.find("element face 6"), 14, "element face 18446744073709551615");
    EXPECT_CONTAINS(error_of(s), "element 'face' declares 18446744073709551615 items");
    s = make_ply(cube(), enc);
    s.replace(s.find("element vertex 8"), 16, "element vertex 99999999999");
    EXPECT_CONTAINS(error_of(s), "beyond 32-bit indices");
  }
}

TEST(PlyFileErrors, TruncatedBinaryBodyNamesTheByteAndTheFace) {
  std::vector<std::vector<double>> tris;
  for (int f = 0; f < 200; ++f)
    tris.push_back({3, 0, 1, 2});
  for (Encoding enc : {Encoding::kLittle, Encoding::kBig}) {
    const std::string s = make_ply({vertices({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), faces(tris)}, enc);
    // Face k starts 13 k bytes before the end of the file minus 200 faces.
    const std::size_t face17 = s.size() - 13 * (200 - 17);
    const std::string cut = s.substr(0, face17 + 5);
    const std::string message = error_of(cut, "cut.ply");
    EXPECT_CONTAINS(message, "cut.ply: file ends at byte " + std::to_string(cut.size()));
    EXPECT_CONTAINS(message, "inside face 17 of 200");
    EXPECT_CONTAINS(message, "vertex_indices");
    // Dropping the last face is found too.
    EXPECT_CONTAINS(error_of(s.substr(0, s.size() - 13)), "inside face 199 of 200");
    EXPECT_CONTAINS(error_of(s.substr(0, s.size() - 1)), "inside face 199 of 200");
  }
  // The vertex block is checked as a whole, and names the vertex and property cut off
  // (here after the faces, so that the header's counts still fit the file).
  const std::string v =
      make_ply({faces({{3, 0, 1, 2}, {3, 2, 1, 0}}), vertices({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}})},
               Encoding::kLittle);
  EXPECT_CONTAINS(
      error_of(v.substr(0, v.size() - 2)),
      "file ends at byte " + std::to_string(v.size() - 2) + " inside vertex 2 of 3 (property 'z')");
}

TEST(PlyFileErrors, TruncatedOrMalformedAscii) {
  const std::string good = make_ply(cube(), Encoding::kAscii);  // header lines 1..10
  ASSERT_EQ(good.substr(good.find("end_header"), 11), "end_header\n");
  std::string cut = good.substr(0, good.size() - 4);  // the last face loses an index
  EXPECT_CONTAINS(
      error_of(cut),
      "bad.ply:24: file ends inside face 5 of 6 (property 'vertex_indices', a list of 4");
  cut = good.substr(0, good.size() - 1);  // no newline at the end is fine
  expect_same(read_ply_buffer(cut, "cut.ply"), read_ply_buffer(good, "good.ply"));
  const std::string last = make_ply(
      {faces({{3, 0, 1, 2}}), vertices({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}})}, Encoding::kAscii);
  EXPECT_CONTAINS(error_of(last.substr(0, last.size() - 2)),
                  "bad.ply:14: file ends inside vertex 2 of 3 (property 'z')");
  EXPECT_CONTAINS(error_of(good.substr(0, good.rfind("4 0 4 7 3"))),
                  "bad.ply:24: file ends before face 5 of 6");
  std::string s = good;
  s.replace(s.find("\n0 1 1\n"), 7, "\n0 1\n");
  EXPECT_CONTAINS(error_of(s), "bad.ply:18: vertex 7 of 8: the line ends before property 'z'");
  s = good;
  s.replace(s.find("\n0 1 1\n"), 7, "\n0 1 1 5\n");
  EXPECT_CONTAINS(error_of(s), "bad.ply:18: vertex 7 of 8: unexpected '5' after its last property");
  // Blank lines between items are fine.
  s = good;
  s.replace(s.find("\n0 1 1\n"), 7, "\n\n  \t\r\n0 1 1\n\n");
  expect_same(read_ply_buffer(s, "blank.ply"), read_ply_buffer(good, "good.ply"));
  s = good;
  s.replace(s.find("1 1 0"), 5, "1 1 O");  // the letter O
  EXPECT_CONTAINS(error_of(s), "bad.ply:13: vertex 2 of 8: 'O' is not a number (property 'z')");
  s = good;
  s.replace(s.find("4 4 5 6 7"), 9, "4 4 5 6 7.5");
  EXPECT_CONTAINS(error_of(s), "bad.ply:20: face 1 of 6: vertex index '7.5' is not an integer");
  s = good;
  s.replace(s.find("4 4 5 6 7"), 9, "four 4 5 6 7");
  EXPECT_CONTAINS(error_of(s), "bad.ply:20: face 1 of 6: list count 'four'");
  s = good;
  s.replace(s.find("4 4 5 6 7"), 9, "-4 4 5 6 7");
  EXPECT_CONTAINS(error_of(s),
                  "bad.ply:20: face 1 of 6: list 'vertex_indices' has a negative count");
  s = good;
  s.replace(s.find("4 4 5 6 7"), 9, "5 4 5 6 7");
  EXPECT_CONTAINS(error_of(s), "bad.ply:20: face 1 of 6: list count 5 of 'vertex_indices' is more");
  s = good;
  s.replace(s.find("4 4 5 6 7"), 9, "1000000000000000 4 5 6 7");
  EXPECT_CONTAINS(error_of(s), "bad.ply:20: face 1 of 6: list count 1000000000000000");
}

TEST(PlyFileErrors, IndicesOutOfRangeOrNegative) {
  for (Encoding enc : kEncodings) {
    const auto v = vertices({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    std::string message = error_of(make_ply({v, faces({{3, 0, 1, 2}, {3, 0, 1, 3}})}, enc));
    EXPECT_CONTAINS(message,
                    "face 1 of 2: vertex index 3 is out of range (the file has 3 vertices)");
    EXPECT_CONTAINS(message, enc == Encoding::kAscii ? "bad.ply:15:" : "bad.ply: byte ");
    // One past the last vertex, at each place in a triangle and a quad, int and uint.
    for (const char* type : {"int", "uint"}) {
      for (const auto& face : std::vector<std::vector<double>>{
               {3, 3, 1, 2}, {3, 0, 3, 2}, {3, 0, 1, 3}, {4, 3, 0, 1, 2}, {4, 0, 1, 2, 3}}) {
        EXPECT_CONTAINS(error_of(make_ply({v, faces({{3, 0, 1, 2}, face}, "uchar", type)}, enc)),
                        "face 1 of 2: vertex index 3 is out of range");
      }
    }
    message = error_of(make_ply({v, faces({{3, 0, 1, 2}, {4, 0, 1, 2, -1}})}, enc));
    EXPECT_CONTAINS(message, "face 1 of 2: vertex index -1 is negative");
    message = error_of(make_ply({v, faces({{3, 0, -7, 2}}, "uchar", "short")}, enc));
    EXPECT_CONTAINS(message, "face 0 of 1: vertex index -7 is negative");
    message = error_of(make_ply({v, faces({{3, 0, 1, 300}}, "int", "ushort")}, enc));
    EXPECT_CONTAINS(message, "face 0 of 1: vertex index 300 is out of range");
  }
  // The byte offset is the index's own: the last 4 bytes of the file here.
  const std::string s = make_ply(
      {vertices({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), faces({{3, 0, 1, 5}})}, Encoding::kLittle);
  EXPECT_CONTAINS(error_of(s), "bad.ply: byte " + std::to_string(s.size() - 4) + ": face 0 of 1");
}

TEST(PlyFileErrors, CoordinatesBeyondTheLimit) {
  for (Encoding enc : kEncodings) {
    const std::string message = error_of(
        make_ply({vertices({{0, 0, 0}, {1, 2e38, 0}, {0, 1, 0}}), faces({{3, 0, 1, 2}})}, enc));
    EXPECT_CONTAINS(message, "vertex 1 of 3: y = 1.9999999");
    EXPECT_CONTAINS(message, "e+38 is beyond the largest coordinate magnitude allowed (1e+38)");
    EXPECT_CONTAINS(message, enc == Encoding::kAscii ? "bad.ply:12:" : "bad.ply: byte ");
  }
  const std::string s = make_ply({vertices({{0, 0, 0}, {1, 1, -5e38}}, "double")}, Encoding::kBig);
  EXPECT_CONTAINS(error_of(s), "bad.ply: byte " + std::to_string(s.size() - 8) +
                                   ": vertex 1 of 2: z = -5e+38 is beyond");
  std::string a = make_ply({vertices({{0, 0, 0}, {1, 1, 1}}, "double")}, Encoding::kAscii);
  a.replace(a.rfind("1 1 1"), 5, "1 1e400 1");
  EXPECT_CONTAINS(error_of(a), "bad.ply:10: vertex 1 of 2: y = 1e400 is beyond");
  // Too small for a double is zero, not an error.
  a.replace(a.find("1e400"), 5, "1e-400");
  EXPECT_EQ(read_ply_buffer(a, "tiny").world_position(1).y, 0.0);
}

TEST(PlyFileErrors, NegativeAndAbsurdBinaryListCounts) {
  const auto v = vertices({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  for (Encoding enc : {Encoding::kLittle, Encoding::kBig}) {
    // A char count of -3 (0xfd), with three indices after it.
    std::string s = make_ply({v, faces({{3, 0, 1, 2}}, "char", "int")}, enc);
    s[s.size() - 13] = static_cast<char>(0xfd);
    EXPECT_CONTAINS(error_of(s),
                    "bad.ply: byte " + std::to_string(s.size() - 13) +
                        ": face 0 of 1: list 'vertex_indices' has a negative count (-3)");
    // A uint count of 4294967295 in a file of a few hundred bytes.
    s = make_ply({v, faces({{3, 0, 1, 2}}, "uint", "int")}, enc);
    for (int k = 0; k < 4; ++k)
      s[s.size() - 16 + k] = static_cast<char>(0xff);
    EXPECT_CONTAINS(error_of(s), "file ends at byte " + std::to_string(s.size()) +
                                     " inside face 0 of 1 (property 'vertex_indices', a list of "
                                     "4294967295 items)");
    // The same in a skipped list of another element.
    s = make_ply({v, {"edge", {{"int", "path", "int"}}, {{1, 0}}}}, enc);
    for (int k = 0; k < 4; ++k)
      s[s.size() - 8 + k] = static_cast<char>(0x7f);
    EXPECT_CONTAINS(error_of(s), "inside edge 0 of 1 (property 'path', a list of");
  }
}

TEST(PlyFileErrors, EveryPrefixOfABinaryFileThrows) {
  const std::vector<TestElement> elements = {
      {"vertex",
       {{"float", "x"}, {"float", "y"}, {"float", "z"}, {"uchar", "red"}},
       {{0, 0, 0, 1}, {1, 0, 0, 2}, {0, 1, 0, 3}, {1, 1, 0, 4}}},
      {"face",
       {{"int", "vertex_indices", "uchar"}, {"uchar", "flags"}},
       {{3, 0, 1, 2, 7}, {4, 1, 3, 2, 0, 8}}},
      {"edge", {{"int", "path", "ushort"}}, {{2, 0, 1}, {1, 3}}}};
  for (Encoding enc : {Encoding::kLittle, Encoding::kBig}) {
    const std::string s = make_ply(elements, enc);
    const TriangleMesh full = read_ply_buffer(s, "full.ply");
    EXPECT_EQ(full.triangles, (Triangles{{0, 1, 2}, {1, 3, 2}, {1, 2, 0}}));
    const std::size_t body = s.find("end_header\n") + 11;
    for (std::size_t n = 0; n < s.size(); ++n) {
      const std::string message = error_of(s.substr(0, n), "cut.ply");
      EXPECT_EQ(message.rfind("cut.ply", 0), 0u) << n;
      // In the body: either the header's count check or the exact place the file ends.
      if (n > body && message.find("declares") == std::string::npos) {
        EXPECT_CONTAINS(message, "file ends at byte " + std::to_string(n));
      }
    }
  }
}

}  // namespace
}  // namespace sketch
