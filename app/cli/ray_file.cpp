// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli/ray_file.h"

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/arguments.h"
#include "sketch/io/number_text.h"
#include "sketch/io/parse_error.h"
#include "sketch/mesh/mesh.h"

namespace sketch::cli {

std::vector<RayD> read_rays(std::istream& in, const std::string& name) {
  std::vector<RayD> rays;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto start = line.find_first_not_of(" \t\r");
    if (start == std::string::npos || line[start] == '#') continue;
    std::istringstream fields(line);
    double v[6];
    int count = 0;
    std::string word;
    auto fail = [&](const std::string& what) { throw ParseError::at_line(name, number, what); };
    while (fields >> word) {
      if (count == 6) fail("more than six numbers (expected 'ox oy oz dx dy dz')");
      const NumberText read = read_number(word, v[count]);
      if (read == NumberText::too_large)
        fail("'" + word + "' is too large (coordinates must be within +-1e38)");
      if (read != NumberText::ok) fail("'" + word + "' is not a number");
      if (!std::isfinite(v[count])) fail("'" + word + "' is not finite");
      if (std::abs(v[count]) > kMaxCoordinate)
        fail("'" + word + "' is too large (coordinates must be within +-1e38)");
      ++count;
    }
    if (count != 6)
      fail("expected six numbers 'ox oy oz dx dy dz', found " + std::to_string(count));
    if (v[3] == 0 && v[4] == 0 && v[5] == 0) fail("the direction is zero");
    rays.push_back({{v[0], v[1], v[2]}, {v[3], v[4], v[5]}});
  }
  return rays;
}

std::vector<RayD> read_rays_file(const std::string& path) {
  if (path == "-") return read_rays(std::cin, "<stdin>");
  std::ifstream in(path);
  if (!in) throw ParseError(path, "cannot open file");
  return read_rays(in, path);
}

}  // namespace sketch::cli
