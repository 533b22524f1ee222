// SPDX-License-Identifier: BSD-3-Clause
// The one number parser and the one parse-error type of every reader.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <sstream>

#include "sketch/camera/camera_json.h"
#include "sketch/document/document.h"
#include "sketch/io/number_text.h"
#include "sketch/io/parse_error.h"
#include "sketch/mesh/obj_file.h"
#include "sketch/mesh/ply_file.h"
#include "sketch/strokes/stroke_csv.h"
#include "sketch/tablet/hid_recording.h"

namespace sketch {
namespace {

double number(std::string_view text) {
  double v = -12345;
  EXPECT_EQ(read_number(text, v), NumberText::ok) << text;
  return v;
}

TEST(NumberText, ReadsDecimalWithOptionalPlusAndExponent) {
  EXPECT_EQ(number("1.5"), 1.5);
  EXPECT_EQ(number("+2"), 2.0);
  EXPECT_EQ(number("-2.5e3"), -2500.0);
  EXPECT_EQ(number("1E-3"), 1e-3);
  EXPECT_EQ(number(".5"), 0.5);
  EXPECT_TRUE(std::isnan(number("nan")));
  EXPECT_EQ(number("-inf"), -std::numeric_limits<double>::infinity());
}

TEST(NumberText, ReadsHexadecimalFloatsExactly) {
  EXPECT_EQ(number("0x1.8p3"), 12.0);
  EXPECT_EQ(number("-0x1p-2"), -0.25);
  EXPECT_EQ(number("0x1.fffffffffffffp1023"), std::numeric_limits<double>::max());
  float f = 0;
  EXPECT_EQ(read_number("0x1.0p-149", f), NumberText::ok);
  EXPECT_EQ(f, std::numeric_limits<float>::denorm_min());
}

TEST(NumberText, TheWholeTextMustBeTheNumber) {
  double v = 7;
  for (const char* bad : {"", " 1", "1 ", "1x", "x", "+", "-", "++1", "+-1", "-+1", "--1", "0x",
                          "1,5", "1e", "0x1.8q3"})
    EXPECT_EQ(read_number(bad, v), NumberText::not_a_number) << '\'' << bad << '\'';
  EXPECT_EQ(v, 7);  // untouched on failure
}

TEST(NumberText, TooSmallReadsAsSignedZeroTooLargeIsAnError) {
  EXPECT_EQ(number("1e-400"), 0.0);
  EXPECT_TRUE(std::signbit(number("-1e-400")));
  EXPECT_EQ(number("0.000000001e-330"), 0.0);
  double v = 0;
  EXPECT_EQ(read_number("1e400", v), NumberText::too_large);
  EXPECT_EQ(read_number("-123456789e305", v), NumberText::too_large);
  EXPECT_EQ(read_number("0x1p2000", v), NumberText::too_large);
  float f = 0;
  EXPECT_EQ(read_number("1e39", f), NumberText::too_large);
  EXPECT_EQ(read_number("1e-50", f), NumberText::ok);
  EXPECT_EQ(f, 0.0f);
}

TEST(NumberText, IntegersAreDecimalAndInRange) {
  std::uint32_t u = 0;
  EXPECT_EQ(read_number("+42", u), NumberText::ok);
  EXPECT_EQ(u, 42u);
  EXPECT_EQ(read_number("4294967296", u), NumberText::too_large);
  EXPECT_EQ(read_number("-1", u), NumberText::not_a_number);
  EXPECT_EQ(read_number("1.0", u), NumberText::not_a_number);
  std::int64_t i = 0;
  EXPECT_EQ(read_number("-9223372036854775808", i), NumberText::ok);
  EXPECT_EQ(i, std::numeric_limits<std::int64_t>::min());
}

TEST(ParseError, SaysWhichFileWhereAndWhat) {
  const ParseError line = ParseError::at_line("a.obj", 12, "face 3: vertex index 9 is not in 1..8");
  EXPECT_STREQ(line.what(), "a.obj:12: face 3: vertex index 9 is not in 1..8");
  EXPECT_EQ(line.file(), "a.obj");
  EXPECT_EQ(line.line(), 12u);
  EXPECT_EQ(line.message(), "face 3: vertex index 9 is not in 1..8");
  EXPECT_FALSE(line.byte_offset());

  const ParseError byte = ParseError::at_byte("b.ply", 1024, "file ends inside face 17 of 200");
  EXPECT_STREQ(byte.what(), "b.ply: byte 1024: file ends inside face 17 of 200");
  EXPECT_EQ(byte.byte_offset(), 1024u);
  EXPECT_EQ(byte.line(), 0u);

  const ParseError json = ParseError::at_json("c.sketch.json", "strokes[2].width", "is negative");
  EXPECT_STREQ(json.what(), "c.sketch.json: strokes[2].width: is negative");
  EXPECT_EQ(json.json_path(), "strokes[2].width");

  const ParseError whole("d.csv", "cannot open file");
  EXPECT_STREQ(whole.what(), "d.csv: cannot open file");
  EXPECT_EQ(whole.json_path(), "");
}

/// The ParseError `read` throws (a failure if it throws nothing or something else).
ParseError error_of(const std::function<void()>& read) {
  try {
    read();
  } catch (const ParseError& e) {
    return e;
  }
  ADD_FAILURE() << "no ParseError";
  return ParseError("", "");
}

TEST(ParseError, EveryReaderSaysWhereItsFileIsWrong) {
  const ParseError obj = error_of([] {
    std::istringstream in("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
    read_obj(in, "m.obj");
  });
  EXPECT_EQ(obj.file(), "m.obj");
  EXPECT_EQ(obj.line(), 4u);

  const std::string ply_text =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\nproperty list uchar int "
      "vertex_indices\nend_header\n" +
      std::string(36, '\0') + '\x03' +
      std::string(4, '\0');  // the face's three indices need 12 bytes, 4 are there
  const ParseError ply = error_of([&] { read_ply_buffer(ply_text, "m.ply"); });
  EXPECT_EQ(ply.file(), "m.ply");
  ASSERT_TRUE(ply.byte_offset().has_value()) << ply.what();
  EXPECT_EQ(*ply.byte_offset(), ply_text.size());

  const ParseError csv = error_of([] {
    std::istringstream in("x,y\n1,2\n3,oops\n");
    read_stroke_csv(in, "s.csv");
  });
  EXPECT_EQ(csv.line(), 3u);
  EXPECT_NE(csv.message().find("'oops' is not a number"), std::string::npos);

  const ParseError doc = error_of([] {
    document_from_json(R"({"format": "sketch3d", "version": 1, "planes": [{"point": [0, 0, 0],
                           "normal": [0, 0, "z"]}]})",
                       "d.sketch.json", ".");
  });
  EXPECT_EQ(doc.file(), "d.sketch.json");
  EXPECT_EQ(doc.json_path(), "planes[0].normal[2]") << doc.what();

  const ParseError camera = error_of([] { camera_from_json(R"({"position": 1})", "c.json"); });
  EXPECT_EQ(camera.file(), "c.json");
  EXPECT_EQ(camera.json_path(), "position") << camera.what();

  const ParseError hid = error_of([] {
    std::istringstream in("# a comment\nR: 2 05\n");
    tablet::read_hid_recording(in, "t.hid");
  });
  EXPECT_EQ(hid.file(), "t.hid");
  EXPECT_EQ(hid.line(), 2u) << hid.what();
}

}  // namespace
}  // namespace sketch
