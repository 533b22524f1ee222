// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/strokes/stroke_csv.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "sketch/io/number_text.h"
#include "sketch/strokes/stroke.h"

namespace sketch {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream s(line);
  while (std::getline(s, cell, ',')) {
    const auto a = cell.find_first_not_of(" \t\r");
    const auto b = cell.find_last_not_of(" \t\r");
    out.push_back(a == std::string::npos ? std::string() : cell.substr(a, b - a + 1));
  }
  return out;
}

}  // namespace

std::vector<PenSample> read_stroke_csv(std::istream& in, const std::string& name) {
  std::string line;
  std::size_t number = 0;
  auto fail = [&](const std::string& what) -> void {
    throw ParseError::at_line(name, number, what);
  };
  do {
    if (!std::getline(in, line)) {
      fail("empty file, expected a header 'x,y,pressure,time'");
    }
    ++number;
  } while (line.find_first_not_of(" \t\r") == std::string::npos);
  const std::vector<std::string> header = split(line);
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i)
    column[header[i]] = i;
  if (!column.count("x") || !column.count("y"))
    fail("the header must name columns x and y (found '" + line + "')");
  std::vector<PenSample> samples;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (samples.size() == kMaxStrokeSamples) fail(stroke_sample_limit_message());
    const std::vector<std::string> cells = split(line);
    if (cells.size() != header.size())
      fail("expected " + std::to_string(header.size()) + " values, found " +
           std::to_string(cells.size()));
    auto get = [&](const char* key, double fallback) {
      const auto it = column.find(key);
      if (it == column.end()) return fallback;
      const std::string& c = cells[it->second];
      double v = 0;
      if (read_number(c, v) != NumberText::ok)
        fail(std::string(key) + ": '" + c + "' is not a number");
      if (!std::isfinite(v)) fail(std::string(key) + ": '" + c + "' is not finite");
      return v;
    };
    PenSample s;
    s.x = get("x", 0);
    s.y = get("y", 0);
    s.pressure = get("pressure", 1);
    if (s.pressure < 0 || s.pressure > 1) fail("pressure must be in 0..1");
    s.time = get("time", static_cast<double>(samples.size()) / 200.0);
    s.tilt_x = get("tilt_x", 0);
    s.tilt_y = get("tilt_y", 0);
    samples.push_back(s);
  }
  return samples;
}

std::vector<PenSample> read_stroke_csv_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, "cannot open file");
  return read_stroke_csv(in, path);
}

void write_stroke_csv(const std::vector<PenSample>& samples, std::ostream& out) {
  out << "x,y,pressure,time,tilt_x,tilt_y\n";
  char line[256];
  for (const PenSample& s : samples) {
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", s.x, s.y, s.pressure,
                  s.time, s.tilt_x, s.tilt_y);
    out << line;
  }
}

}  // namespace sketch
