// SPDX-License-Identifier: BSD-3-Clause
// Stroke files: CSV with the header `x,y,pressure,time` (display coordinates per the camera
// contract), one pen sample a row. Read by `sketch3d-cli project` and replayed by the app.
#pragma once

#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sketch/io/parse_error.h"
#include "sketch/strokes/pen_sample.h"

namespace sketch {

/// A stroke file that cannot be read: the one ParseError of every reader ("FILE:LINE: what").
using StrokeFileError = ParseError;

/// Columns may come in any order; `x` and `y` are required, `pressure` (default 1), `time`
/// (default: row index / 200 s), `tilt_x`, `tilt_y` optional; unknown columns are ignored.
/// Errors name the file, the line and what is wrong; a row past kMaxStrokeSamples
/// (sketch/strokes/stroke.h) is one, with stroke_sample_limit_message().
std::vector<PenSample> read_stroke_csv(std::istream& in, const std::string& name);
std::vector<PenSample> read_stroke_csv_file(const std::string& path);
void write_stroke_csv(const std::vector<PenSample>& samples, std::ostream& out);

}  // namespace sketch
