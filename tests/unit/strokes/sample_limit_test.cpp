// SPDX-License-Identifier: BSD-3-Clause
// One limit on the samples of a stroke, with one message, for stroke files (CSV) and documents.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "sketch/document/document.h"
#include "sketch/strokes/stroke.h"
#include "sketch/strokes/stroke_csv.h"
#include "strokes_test_support.h"

namespace sketch {
namespace {

/// The message of what `f` throws as E, or "" when it throws nothing.
template <typename E, typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

std::string csv_rows(std::size_t n) {
  std::string text = "x,y,pressure,time\n";
  text.reserve(n * 12);
  for (std::size_t i = 0; i < n; ++i)
    text += "1,2,0.5," + std::to_string(i % 1000) + "\n";
  return text;
}

/// A document with one stroke of n samples, each null (no hit) and no pieces.
std::string document_with_samples(std::size_t n) {
  std::string samples, nulls;
  samples.reserve(n * 16);
  nulls.reserve(n * 5);
  for (std::size_t i = 0; i < n; ++i) {
    samples += i ? ",[1,2,1,0,0,0]" : "[1,2,1,0,0,0]";
    nulls += i ? ",null" : "null";
  }
  return R"({"format": "sketch3d", "version": 1, "planes": [{"point": [0,0,0], "normal": [0,0,1]}],
    "strokes": [{"camera": {"position": [0,0,5], "focal_point": [0,0,0], "view_up": [0,1,0],
      "view_angle": 30, "parallel_projection": false, "parallel_scale": 1, "viewport": [400,300]},
      "samples": [)" +
         samples + R"(], "points": [)" + nulls + R"(], "attachments": [)" + nulls +
         R"(], "pieces": [],
      "curve": {"type": "bezier", "segments": []}}]})";
}

TEST(StrokeSampleLimit, StrokeFilesAndDocumentsRefuseOnePastItWithOneMessage) {
  EXPECT_EQ(kMaxStrokeSamples, 1'000'000u);
  const std::string message = stroke_sample_limit_message();
  EXPECT_EQ(message, "more than the limit of 1000000 samples in one stroke");

  // At the limit both load.
  {
    std::istringstream in(csv_rows(kMaxStrokeSamples));
    EXPECT_EQ(read_stroke_csv(in, "at.csv").size(), kMaxStrokeSamples);
  }
  // One past it: the CSV names the row that is one too many.
  std::istringstream past(csv_rows(kMaxStrokeSamples + 1));
  const std::string csv = error_of<StrokeFileError>([&] { read_stroke_csv(past, "past.csv"); });
  EXPECT_EQ(csv, "past.csv:" + std::to_string(kMaxStrokeSamples + 2) + ": " + message);

  testing::TempFolder folder;
  const std::string at = folder.write("at.sketch.json", document_with_samples(kMaxStrokeSamples));
  EXPECT_EQ(load_document(at).strokes.at(0).stroke.samples.size(), kMaxStrokeSamples);
  const std::string path =
      folder.write("past.sketch.json", document_with_samples(kMaxStrokeSamples + 1));
  const std::string doc = error_of<DocumentError>([&] { load_document(path); });
  EXPECT_EQ(doc, path + ": strokes[0].samples: " + message);
}

}  // namespace
}  // namespace sketch
