// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/mesh/off_file.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>
#include <vector>

#include "sketch/io/number_text.h"

namespace sketch {
namespace {

/// Lines of an OFF file with comments and blank lines skipped, split into tokens.
class OffLines {
 public:
  OffLines(std::istream& in, const std::string& name) : in_(in), name_(name) {}

  /// Next non-empty line's tokens; false at end of file.
  bool next(std::vector<std::string_view>& tokens) {
    while (std::getline(in_, line_)) {
      ++number_;
      const auto hash = line_.find('#');
      if (hash != std::string::npos) line_.resize(hash);
      tokens.clear();
      std::string_view rest(line_);
      while (!rest.empty()) {
        const auto start = rest.find_first_not_of(" \t\r\f\v");
        if (start == std::string_view::npos) break;
        rest.remove_prefix(start);
        const auto stop = std::min(rest.find_first_of(" \t\r\f\v"), rest.size());
        tokens.push_back(rest.substr(0, stop));
        rest.remove_prefix(stop);
      }
      if (!tokens.empty()) return true;
    }
    return false;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw ParseError::at_line(name_, number_, what);
  }
  void require(bool ok, const std::string& what) const {
    if (!ok) fail(what);
  }

 private:
  std::istream& in_;
  const std::string& name_;
  std::string line_;
  std::size_t number_ = 0;
};

template <typename T>
bool parse(std::string_view s, T& value) {
  return read_number(s, value) == NumberText::ok;
}

}  // namespace

TriangleMesh read_off(std::istream& in, const std::string& name, const CancelToken* cancel) {
  throw_if_cancelled(cancel);
  CancelPoll poll(cancel);
  OffLines lines(in, name);
  std::vector<std::string_view> tok;
  if (!lines.next(tok)) lines.fail("empty file, expected an OFF header");

  // Header: [ST][C][N][4][n]OFF, optionally followed by the counts on the same line.
  std::string_view head = tok[0];
  if (head.size() < 3 || head.substr(head.size() - 3) != "OFF")
    lines.fail("not an OFF file: the first word is '" + std::string(head.substr(0, 40)) + "'");
  if (head.find('4') != std::string_view::npos || head.find('n') != std::string_view::npos)
    lines.fail("only 3D OFF is supported, not '" + std::string(head) + "'");
  std::size_t first = 1;
  if (tok.size() > 1 && tok[1] == "BINARY") lines.fail("binary OFF is not supported");
  if (tok.size() == 1) {
    if (!lines.next(tok)) lines.fail("missing vertex and face counts");
    first = 0;
  }
  std::size_t nv = 0, nf = 0;
  lines.require(tok.size() >= first + 2 && parse(tok[first], nv) && parse(tok[first + 1], nf),
                "expected 'vertices faces edges' counts");
  // A count beyond what the file could hold is a corrupt header; refuse before allocating.
  constexpr std::size_t kMaxCount = std::size_t{1} << 31;
  lines.require(nv < kMaxCount && nf < kMaxCount, "vertex or face count is absurdly large");

  TriangleMesh mesh;
  std::vector<Vec3d> world;
  world.reserve(std::min<std::size_t>(nv, 1 << 20));  // a hostile count costs no more
  for (std::size_t i = 0; i < nv; ++i) {
    poll.tick();
    if (!lines.next(tok))
      lines.fail("file ends after " + std::to_string(i) + " of " + std::to_string(nv) +
                 " vertices");
    Vec3d p;
    lines.require(tok.size() >= 3 && parse(tok[0], p.x) && parse(tok[1], p.y) && parse(tok[2], p.z),
                  "vertex " + std::to_string(i) + ": expected three numbers");
    for (std::size_t a = 0; a < 3; ++a)
      lines.require(!std::isfinite(p[a]) || std::abs(p[a]) <= kMaxCoordinate,
                    "vertex " + std::to_string(i) + ": coordinate '" + std::string(tok[a]) +
                        "' is too large (at most 1e38 in magnitude)");
    world.push_back(p);
  }
  set_world_positions(mesh, world);
  std::vector<std::uint32_t> poly;
  for (std::size_t f = 0; f < nf; ++f) {
    poll.tick();
    if (!lines.next(tok))
      lines.fail("file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
    std::size_t n = 0;
    lines.require(parse(tok[0], n), "face " + std::to_string(f) + ": expected a vertex count");
    lines.require(n < tok.size(), "face " + std::to_string(f) + ": has fewer than " +
                                      std::to_string(n) + " vertex indices");
    poly.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
      lines.require(parse(tok[j + 1], poly[j]) && poly[j] < nv,
                    "face " + std::to_string(f) + ": vertex index '" + std::string(tok[j + 1]) +
                        "' is not in 0.." + std::to_string(nv == 0 ? 0 : nv - 1));
    }
    mesh.add_polygon(poly.data(), n);
  }
  return mesh;
}

TriangleMesh read_off_file(const std::string& path, const CancelToken* cancel) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, "cannot open file");
  return read_off(in, path, cancel);
}

}  // namespace sketch
