// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: arbitrary bytes as a stroke CSV file (read_stroke_csv). Reading either
// succeeds or throws StrokeFileError (any other exception, a crash or a sanitizer report is a
// finding). Every sample read is finite with pressure in 0..1, there are at most
// kMaxStrokeSamples of them and never more than the file has lines; write_stroke_csv of them
// reads back to the same samples, exactly.
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_common.h"
#include "sketch/strokes/stroke.h"
#include "sketch/strokes/stroke_csv.h"

namespace {

void check_samples(const std::vector<sketch::PenSample>& samples, std::size_t lines) {
  FUZZ_CHECK(samples.size() <= sketch::kMaxStrokeSamples);
  FUZZ_CHECK(samples.size() <= lines);
  for (const sketch::PenSample& s : samples) {
    FUZZ_CHECK(std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.time));
    FUZZ_CHECK(std::isfinite(s.tilt_x) && std::isfinite(s.tilt_y));
    FUZZ_CHECK(s.pressure >= 0 && s.pressure <= 1);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<sketch::PenSample> samples;
  try {
    std::istringstream in(text);
    samples = sketch::read_stroke_csv(in, "fuzz.csv");
  } catch (const sketch::StrokeFileError&) {
    return 0;
  }
  // A header line and one line per sample (getline also ends the last unterminated line).
  std::size_t lines = 0;
  for (char c : text)
    lines += c == '\n';
  check_samples(samples, lines);

  std::ostringstream out;
  sketch::write_stroke_csv(samples, out);
  std::vector<sketch::PenSample> again;
  try {
    std::istringstream in(out.str());
    again = sketch::read_stroke_csv(in, "saved.csv");
  } catch (const sketch::StrokeFileError& e) {
    std::fprintf(stderr, "written samples do not read back: %s\n", e.what());
    FUZZ_CHECK(!"written samples read back");
  }
  FUZZ_CHECK(again == samples);
  return 0;
}
