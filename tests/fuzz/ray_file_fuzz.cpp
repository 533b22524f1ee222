// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: arbitrary bytes as a ray file of `sketch3d-cli raycast` (read_rays, compiled
// from app/cli/ray_file.cpp). Reading either succeeds or throws ParseError (any other
// exception, a crash or a sanitizer report is a finding). Every ray read has six finite
// numbers within +-kMaxCoordinate and a non-zero direction, there are no more rays than lines,
// and the rays written back out ('%.17g', with a comment and a blank line) read back exactly.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "cli/ray_file.h"
#include "fuzz_common.h"
#include "sketch/io/parse_error.h"
#include "sketch/mesh/mesh.h"

namespace {

bool within_limits(const sketch::Vec3d& v) {
  for (double c : {v.x, v.y, v.z})
    if (!std::isfinite(c) || std::abs(c) > sketch::kMaxCoordinate) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<sketch::RayD> rays;
  try {
    std::istringstream in(text);
    rays = sketch::cli::read_rays(in, "fuzz.rays");
  } catch (const sketch::ParseError&) {
    return 0;
  }
  std::size_t lines = 0;
  for (char c : text)
    lines += c == '\n';
  FUZZ_CHECK(rays.size() <= lines + 1);
  std::string written = "# ox oy oz dx dy dz\n\n";
  for (const sketch::RayD& r : rays) {
    FUZZ_CHECK(within_limits(r.origin) && within_limits(r.direction));
    FUZZ_CHECK(!(r.direction == sketch::Vec3d{0, 0, 0}));
    char line[256];
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g %.17g %.17g %.17g\n", r.origin.x,
                  r.origin.y, r.origin.z, r.direction.x, r.direction.y, r.direction.z);
    written += line;
  }

  std::vector<sketch::RayD> again;
  try {
    std::istringstream in(written);
    again = sketch::cli::read_rays(in, "saved.rays");
  } catch (const sketch::ParseError& e) {
    std::fprintf(stderr, "written rays do not read back: %s\n", e.what());
    FUZZ_CHECK(!"written rays read back");
  }
  FUZZ_CHECK(again.size() == rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i)
    FUZZ_CHECK(again[i].origin == rays[i].origin && again[i].direction == rays[i].direction);
  return 0;
}
