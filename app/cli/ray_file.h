// SPDX-License-Identifier: GPL-3.0-or-later
// Ray files of `sketch3d-cli raycast`: one ray a line, "ox oy oz dx dy dz".
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "sketch/geometry/ray.h"

namespace sketch::cli {

/// Blank lines and lines starting with '#' are skipped. A malformed line throws ParseError
/// naming the file, the line number and what is wrong. Numbers as read_number reads them
/// (decimal, or hexadecimal floats such as 0x1.8p3 for exact values).
std::vector<RayD> read_rays(std::istream& in, const std::string& name);
std::vector<RayD> read_rays_file(const std::string& path);

}  // namespace sketch::cli
