// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/mesh/obj_file.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

#include "sketch/io/number_text.h"

namespace sketch {
namespace {

constexpr bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

/// The statements of an OBJ file: one physical line at a time, read into one reused string,
/// with `#` comments cut off and lines ending in a backslash joined to the next one.
class ObjStatements {
 public:
  ObjStatements(std::istream& in, const std::string& name) : in_(in), name_(name) {}

  /// The next statement (possibly blank); false at the end of the file. The view stays valid
  /// until the next call.
  bool next(std::string_view& statement) {
    pieces_.clear();
    bool joining = false;
    while (std::getline(in_, line_)) {
      ++number_;
      std::string_view piece(line_);
      if (number_ == 1 && piece.starts_with("\xEF\xBB\xBF")) piece.remove_prefix(3);  // UTF-8 BOM
      piece = piece.substr(0, piece.find('#'));
      while (!piece.empty() && is_blank(piece.back()))
        piece.remove_suffix(1);
      const bool continues = !piece.empty() && piece.back() == '\\';
      if (continues) piece.remove_suffix(1);
      if (!continues && !joining) {
        statement = piece;
        return true;
      }
      if (!joining) joined_.clear();
      joining = true;
      pieces_.emplace_back(joined_.size(), number_);
      joined_.append(piece);
      joined_.push_back(' ');
      if (!continues) break;
    }
    if (!joining) return false;
    statement = joined_;  // also when the file ends right after a backslash
    return true;
  }

  /// The line number of a character of the current statement.
  std::size_t line_of(const char* p) const {
    if (pieces_.empty()) return number_;
    const auto offset = static_cast<std::size_t>(p - joined_.data());
    std::size_t line = pieces_.front().second;
    for (const auto& [start, number] : pieces_)
      if (start <= offset) line = number;
    return line;
  }

  std::size_t lines_read() const { return number_; }

  [[noreturn]] void fail_at(std::size_t line, const std::string& what) const {
    throw ParseError::at_line(name_, line, what);
  }
  [[noreturn]] void fail(std::string_view token, const std::string& what) const {
    fail_at(line_of(token.data()), what);
  }

 private:
  std::istream& in_;
  const std::string& name_;
  std::string line_;
  std::string joined_;  // a statement spread over continuation lines
  /// Where each physical line of a joined statement starts in joined_, and its number.
  std::vector<std::pair<std::size_t, std::size_t>> pieces_;
  std::size_t number_ = 0;
};

/// Splits a statement at blanks.
class Tokens {
 public:
  explicit Tokens(std::string_view s) : rest_(s) {}
  bool next(std::string_view& token) {
    // Plain loops: string_view::find_first_of calls memchr for every character.
    std::size_t start = 0;
    while (start < rest_.size() && is_blank(rest_[start]))
      ++start;
    if (start == rest_.size()) return false;
    std::size_t stop = start;
    while (stop < rest_.size() && !is_blank(rest_[stop]))
      ++stop;
    token = rest_.substr(start, stop - start);
    rest_.remove_prefix(stop);
    return true;
  }
  /// Where the statement ends, for "missing ..." errors.
  std::string_view end() const { return rest_.substr(rest_.size()); }

 private:
  std::string_view rest_;
};

/// A token as quoted in an error message (long garbage is cut short).
std::string quoted(std::string_view token) {
  constexpr std::size_t kMax = 40;
  if (token.size() <= kMax) return "'" + std::string(token) + "'";
  return "'" + std::string(token.substr(0, kMax)) + "...'";
}

/// The whole token as a number (a leading '+' allowed, as some exporters write it).
template <typename T>
bool parse_number(std::string_view s, T& value) {
  return read_number(s, value) == NumberText::ok;
}

/// Parses one face corner, "v", "v/vt", "v//vn" or "v/vt/vn", into its vertex index; the
/// texture and normal indices must be nonzero integers but are otherwise ignored. Returns
/// what is wrong, or nullptr.
const char* parse_corner(std::string_view token, std::int64_t& vertex) {
  constexpr const char* kForm = "expected v, v/vt, v//vn or v/vt/vn with integer indices";
  const auto slash = token.find('/');
  if (!parse_number(token.substr(0, slash), vertex)) return kForm;
  if (slash == std::string_view::npos) return nullptr;
  const std::string_view rest = token.substr(slash + 1);
  const auto slash2 = rest.find('/');
  const std::string_view vt = rest.substr(0, slash2);
  std::int64_t index = 0;
  if (!vt.empty() || slash2 == std::string_view::npos) {
    if (!parse_number(vt, index)) return kForm;
    if (index == 0) return "texture index 0 (OBJ indices start at 1)";
  }
  if (slash2 == std::string_view::npos) return nullptr;
  if (!parse_number(rest.substr(slash2 + 1), index)) return kForm;
  if (index == 0) return "normal index 0 (OBJ indices start at 1)";
  return nullptr;
}

/// "3 vertices" or "no vertices".
std::string vertices(std::size_t count) {
  if (count == 0) return "no vertices";
  return std::to_string(count) + (count == 1 ? " vertex" : " vertices");
}

/// A face corner that refers to a vertex not yet defined; checked at the end of the file.
struct ForwardReference {
  std::int64_t index;  // 1-based, as written
  std::size_t line;
};

}  // namespace

TriangleMesh read_obj(std::istream& in, const std::string& name, const CancelToken* cancel) {
  throw_if_cancelled(cancel);
  CancelPoll poll(cancel);
  ObjStatements statements(in, name);
  std::vector<Vec3d> world;
  TriangleMesh mesh;
  std::vector<std::uint32_t> polygon;
  // Only references beyond every earlier forward reference are kept: an earlier line with a
  // larger index is out of range whenever a later one is, and is reported first.
  std::vector<ForwardReference> forward;
  constexpr std::int64_t kMaxVertices = std::numeric_limits<std::uint32_t>::max();

  std::string_view statement, keyword, token;
  while (statements.next(statement)) {
    poll.tick();
    Tokens tokens(statement);
    if (!tokens.next(keyword)) continue;  // blank line or comment

    if (keyword == "v") {
      if (static_cast<std::int64_t>(world.size()) >= kMaxVertices)
        statements.fail(keyword, "too many vertices (at most " + std::to_string(kMaxVertices) +
                                     " are supported)");
      Vec3d p;
      for (std::size_t i = 0; i < 3; ++i) {
        if (!tokens.next(token))
          statements.fail(tokens.end(), "a vertex needs 3 coordinates, found " + std::to_string(i));
        if (!parse_number(token, p[i]))
          statements.fail(token, "malformed number " + quoted(token) + " in a vertex");
        // NaN and infinity are kept: the mesh reports such vertices and the BVH skips them.
        if (std::isfinite(p[i]) && std::abs(p[i]) > kMaxCoordinate) {
          std::ostringstream what;
          what << "coordinate " << quoted(token) << " is too large (coordinates must be within +-"
               << kMaxCoordinate << ")";
          statements.fail(token, what.str());
        }
      }
      // An optional w, or colour values r g b [a]: checked as numbers, otherwise ignored.
      double ignored;
      while (tokens.next(token))
        if (!parse_number(token, ignored))
          statements.fail(token, "malformed number " + quoted(token) + " in a vertex");
      world.push_back(p);

    } else if (keyword == "f") {
      polygon.clear();
      ForwardReference furthest{0, 0};
      while (tokens.next(token)) {
        std::int64_t index = 0;
        if (const char* what = parse_corner(token, index))
          statements.fail(token, "bad face corner " + quoted(token) + ": " + what);
        const auto defined = static_cast<std::int64_t>(world.size());
        if (index == 0) statements.fail(token, "vertex index 0 (OBJ indices start at 1)");
        if (index < 0) {
          // Relative to the vertices defined so far: -1 is the last one.
          if (index < -defined)
            statements.fail(token, "vertex index " + std::to_string(index) +
                                       " is out of range: the lines above define " +
                                       vertices(world.size()) + " (valid negative indices: " +
                                       (defined == 0 ? "none" : std::to_string(-defined) + "..-1") +
                                       ")");
          polygon.push_back(static_cast<std::uint32_t>(defined + index));
          continue;
        }
        if (index > kMaxVertices)
          statements.fail(token, "vertex index " + std::to_string(index) +
                                     " is out of range (at most " + std::to_string(kMaxVertices) +
                                     " vertices are supported)");
        if (index > defined && index > furthest.index)
          furthest = {index, statements.line_of(token.data())};
        polygon.push_back(static_cast<std::uint32_t>(index - 1));
      }
      if (polygon.size() < 3)
        statements.fail(
            keyword, "a face needs at least 3 vertices, found " + std::to_string(polygon.size()));
      if (furthest.index > 0 && (forward.empty() || furthest.index > forward.back().index))
        forward.push_back(furthest);
      mesh.add_polygon(polygon.data(), polygon.size());
    }
    // Everything else (vt, vn, vp, g, o, s, usemtl, mtllib, l, p, curv, ...) is not a surface.
  }
  if (in.bad()) statements.fail_at(statements.lines_read(), "read error");

  for (const ForwardReference& ref : forward)
    if (ref.index > static_cast<std::int64_t>(world.size()))
      statements.fail_at(
          ref.line, "vertex index " + std::to_string(ref.index) +
                        " is out of range: the file has " + vertices(world.size()) +
                        (world.empty() ? "" : " (valid: 1.." + std::to_string(world.size()) + ")"));
  set_world_positions(mesh, world);
  return mesh;
}

TriangleMesh read_obj_file(const std::string& path, const CancelToken* cancel) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, "cannot open file");
  return read_obj(in, path, cancel);
}

}  // namespace sketch
