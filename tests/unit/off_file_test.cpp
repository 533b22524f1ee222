// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/mesh/off_file.h"

#include <gtest/gtest.h>

#include <sstream>

namespace sketch {
namespace {

TriangleMesh parse(const std::string& text) {
  std::istringstream in(text);
  return read_off(in, "test.off");
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const MeshFileError& e) {
    return e.what();
  }
  return "";
}

TEST(OffFile, ReadsCommentsQuadsAndColours) {
  const TriangleMesh m = parse(
      "OFF\n# a comment\n\n5 2 0\n0 0 0\n1 0 0\n1 1 0  # trailing\n0 1 0\n0.5 0.5 1e0\n"
      "4 0 1 2 3 255 0 0\n3 0 1 4\n");
  ASSERT_EQ(m.positions.size(), 5u);
  ASSERT_EQ(m.triangle_count(), 3u);
  EXPECT_EQ(m.triangles[1], (std::array<std::uint32_t, 3>{0, 2, 3}));
  EXPECT_EQ(m.triangles[2], (std::array<std::uint32_t, 3>{0, 1, 4}));
  EXPECT_FLOAT_EQ(m.positions[4].z, 1);
}

TEST(OffFile, CountsOnTheHeaderLine) {
  const TriangleMesh m = parse("OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(m.triangle_count(), 1u);
  EXPECT_EQ(
      parse("COFF\n3 1 0\n0 0 0 1 1 1 1\n1 0 0 1 1 1 1\n0 1 0 1 1 1 1\n3 0 1 2\n").triangle_count(),
      1u);
}

TEST(OffFile, ErrorsNameTheLineAndTheProblem) {
  EXPECT_EQ(error_of(""), "test.off:0: empty file, expected an OFF header");
  EXPECT_NE(error_of("PLY\n").find("not an OFF file"), std::string::npos);
  EXPECT_NE(error_of("OFF\n3 1 0\n0 0 0\n1 x 0\n").find("test.off:4: vertex 1"), std::string::npos);
  EXPECT_NE(error_of("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n").find("test.off:6: face 0"),
            std::string::npos);
  EXPECT_NE(error_of("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").find("1 of 2 faces"),
            std::string::npos);
  EXPECT_NE(error_of("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n").find("fewer than 4"),
            std::string::npos);
  // A vertex count whose "+ 1" wraps around (found by fuzz_off): an error, not a huge resize.
  EXPECT_NE(error_of("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n18446744073709551615 0 1 2\n")
                .find("test.off:6: face 0: has fewer than 18446744073709551615"),
            std::string::npos);
  EXPECT_NE(error_of("OFF\n99999999999 1 0\n").find("absurdly large"), std::string::npos);
  EXPECT_NE(error_of("OFF BINARY\n").find("binary"), std::string::npos);
  EXPECT_NE(error_of("OFF\n3 1 0\n0 0 0\n").find("1 of 3 vertices"), std::string::npos);
}

TEST(OffFile, MissingFile) {
  try {
    read_off_file("/nonexistent/dir/mesh.off");
    FAIL();
  } catch (const MeshFileError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/dir/mesh.off: cannot open file");
  }
}

}  // namespace
}  // namespace sketch
