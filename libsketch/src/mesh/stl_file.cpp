// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/mesh/stl_file.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sketch/bvh/huge_page_allocator.h"
#include "sketch/io/number_text.h"

namespace sketch {
namespace {

constexpr std::size_t kHeaderBytes = 80;
constexpr std::size_t kBodyOffset = kHeaderBytes + 4;  // the header, then the triangle count
constexpr std::size_t kRecordBytes = 50;               // normal, 3 vertices, attribute count

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

std::string too_large(double v) {
  return "coordinate " + number_text(v) + " is beyond the largest coordinate magnitude allowed (" +
         number_text(kMaxCoordinate) + ")";
}

bool beyond_max_coordinate(double v) {
  return std::isfinite(v) && std::abs(v) > kMaxCoordinate;
}

/// Gives corners with equal coordinates one vertex index, in order of first appearance: an open
/// addressing hash table of (hash, index) over the vertices so far. Equality is of values, so
/// 0 and -0 are one vertex; a corner with a NaN coordinate is always a vertex of its own.
class VertexMerger {
 public:
  VertexMerger(std::size_t corners, const CancelToken* cancel) : cancel_(cancel) {
    std::size_t slots = 1024;
    while (slots < corners / 12)  // a connected mesh has about a sixth as many vertices;
      slots *= 2;                 // grow() doubles the table as needed
    slots_ = empty_table(slots);
    world_.reserve(std::min<std::size_t>(corners, std::size_t{1} << 24));
  }

  std::uint32_t vertex(Vec3d p) {
    if (std::isnan(p.x) || std::isnan(p.y) || std::isnan(p.z)) return append(p);
    p = {p.x + 0.0, p.y + 0.0, p.z + 0.0};  // -0 becomes +0: one hash for equal values
    const std::uint64_t h = hash(p);
    const auto tag = static_cast<std::uint32_t>(h >> 32);
    for (std::size_t s = h & (slots_.size() - 1);; s = (s + 1) & (slots_.size() - 1)) {
      const std::uint64_t slot = slots_[s];
      if (slot == kEmpty) {
        const std::uint32_t index = append(p);
        slots_[s] = std::uint64_t{tag} << 32 | index;
        if (++filled_ * 5 > slots_.size() * 3) grow();  // at most 60% full
        return index;
      }
      if (static_cast<std::uint32_t>(slot >> 32) != tag) continue;
      const auto index = static_cast<std::uint32_t>(slot);
      const Vec3d& q = world_[index];
      if (q.x == p.x && q.y == p.y && q.z == p.z) return index;
    }
  }

  std::vector<Vec3d>& world() { return world_; }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};

  static std::uint64_t hash(const Vec3d& p) {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (double v : {p.x, p.y, p.z}) {
      h ^= std::bit_cast<std::uint64_t>(v);
      h *= 0xff51afd7ed558ccdull;
      h ^= h >> 32;
    }
    return h;
  }

  std::uint32_t append(const Vec3d& p) {
    if (world_.size() >= std::size_t{0xffffffff}) throw std::length_error("too many vertices");
    world_.push_back(p);
    return static_cast<std::uint32_t>(world_.size() - 1);
  }

  using Table = std::vector<std::uint64_t, HugePageAllocator<std::uint64_t>>;

  /// A table of `size` empty slots, filled in pieces with a cancel poll between them (a large
  /// table is tens of megabytes of fresh pages).
  Table empty_table(std::size_t size) const {
    Table t;
    t.reserve(size);
    for (std::size_t done = 0; done < size; done += kPollItems) {
      throw_if_cancelled(cancel_);
      t.insert(t.end(), std::min(kPollItems, size - done), kEmpty);
    }
    return t;
  }

  /// Twice the slots, every vertex hashed into them again (polling as it goes).
  void grow() {
    Table old = empty_table(slots_.size() * 2);
    old.swap(slots_);
    for (std::size_t i = 0; i < old.size(); ++i) {
      if (i % kPollItems == 0) throw_if_cancelled(cancel_);
      const std::uint64_t slot = old[i];
      if (slot == kEmpty) continue;
      const std::uint64_t h = hash(world_[static_cast<std::uint32_t>(slot)]);
      std::size_t s = h & (slots_.size() - 1);
      while (slots_[s] != kEmpty)
        s = (s + 1) & (slots_.size() - 1);
      slots_[s] = slot;
    }
  }

  static constexpr std::size_t kPollItems = 65536;
  const CancelToken* cancel_;
  Table slots_;
  std::size_t filled_ = 0;
  std::vector<Vec3d> world_;
};

/// The mesh being built: corners merged into vertices, triangles whose corners merge dropped.
class StlMesh {
 public:
  StlMesh(std::size_t triangles, const CancelToken* cancel)
      : cancel_(cancel), merger_(3 * triangles, cancel) {
    mesh_.triangles.reserve(std::min<std::size_t>(triangles, std::size_t{1} << 24));
  }

  void add(const Vec3d corners[3]) {
    const std::array<std::uint32_t, 3> t = {merger_.vertex(corners[0]), merger_.vertex(corners[1]),
                                            merger_.vertex(corners[2])};
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) mesh_.triangles.push_back(t);
  }

  TriangleMesh finish(const std::string& name) {
    try {
      set_world_positions(mesh_, merger_.world(), cancel_);
    } catch (const std::range_error& e) {  // not expected: coordinates are checked as read
      throw MeshFileError(name, e.what());
    }
    return std::move(mesh_);
  }

 private:
  const CancelToken* cancel_;
  VertexMerger merger_;
  TriangleMesh mesh_;
};

float load_float_le(const char* p) {
  std::uint32_t bits;
  std::memcpy(&bits, p, 4);
  if constexpr (std::endian::native == std::endian::big) bits = __builtin_bswap32(bits);
  return std::bit_cast<float>(bits);
}

std::uint32_t load_uint32_le(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  if constexpr (std::endian::native == std::endian::big) v = __builtin_bswap32(v);
  return v;
}

TriangleMesh read_binary(std::string_view bytes, const std::string& name,
                         const CancelToken* cancel) {
  const std::uint64_t count = load_uint32_le(bytes.data() + kHeaderBytes);
  const std::uint64_t expected = kBodyOffset + kRecordBytes * count;
  if (bytes.size() < expected) {
    const std::uint64_t item = (bytes.size() - kBodyOffset) / kRecordBytes;
    throw ParseError::ends_at(name, bytes.size(),
                              "inside triangle " + std::to_string(item) + " of " +
                                  std::to_string(count) + " (a binary STL of " +
                                  std::to_string(count) + " triangles has " +
                                  std::to_string(expected) + " bytes)");
  }
  if (bytes.size() > expected)
    throw ParseError::at_byte(
        name, kHeaderBytes,
        "the triangle count says " + std::to_string(count) + " triangles, which take " +
            std::to_string(expected) + " bytes, but the file has " + std::to_string(bytes.size()) +
            " (and it is not ASCII STL: it does not start with 'solid' as text)");
  CancelPoll poll(cancel);
  StlMesh mesh(count, cancel);
  for (std::uint64_t k = 0; k < count; ++k) {
    poll.tick();
    const std::size_t record = kBodyOffset + kRecordBytes * k;
    Vec3d corners[3];
    for (int j = 0; j < 3; ++j)
      for (int a = 0; a < 3; ++a) {
        const std::size_t at = record + 12 + 12 * j + 4 * a;  // after the normal
        const double v = load_float_le(bytes.data() + at);
        if (beyond_max_coordinate(v))
          throw ParseError::at_byte(name, at,
                                    "triangle " + std::to_string(k) + " of " +
                                        std::to_string(count) + ", vertex " +
                                        std::to_string(j + 1) + ": " + too_large(v));
        corners[j][a] = v;
      }
    mesh.add(corners);
  }
  return mesh.finish(name);
}

// ---- ASCII

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

/// Lines of an ASCII STL file held in memory, split into words.
class StlLines {
 public:
  StlLines(std::string_view bytes, const std::string& name) : rest_(bytes), name_(name) {}

  /// The next line with a word on it; false at the end of the file.
  bool next() {
    while (!rest_.empty()) {
      const std::size_t newline = rest_.find('\n');
      std::string_view line = rest_.substr(0, newline);
      rest_ = newline == std::string_view::npos ? std::string_view() : rest_.substr(newline + 1);
      ++number_;
      words_.clear();
      while (true) {
        std::size_t start = 0;
        while (start < line.size() && is_blank(line[start]))
          ++start;
        if (start == line.size()) break;
        std::size_t stop = start;
        while (stop < line.size() && !is_blank(line[stop]))
          ++stop;
        words_.push_back(line.substr(start, stop - start));
        line.remove_prefix(stop);
      }
      if (!words_.empty()) return true;
    }
    return false;
  }

  /// Word i of the line, lower case (keywords are case-insensitive); empty past the last.
  std::string keyword(std::size_t i) const {
    std::string k(i < words_.size() ? words_[i] : std::string_view());
    for (char& c : k)
      if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return k;
  }
  std::size_t size() const { return words_.size(); }
  std::string_view word(std::size_t i) const { return words_[i]; }

  [[noreturn]] void fail(const std::string& what) const {
    throw ParseError::at_line(name_, number_, what);
  }
  [[noreturn]] void fail_at_end(const std::string& expected) const {
    throw ParseError::at_line(name_, number_, "the file ends where " + expected + " was expected");
  }

  /// Reads the next line and checks that it is `words` (e.g. "outer loop"), nothing more.
  void expect(std::initializer_list<const char*> words, const std::string& what) {
    if (!next()) fail_at_end("'" + what + "'");
    std::size_t i = 0;
    for (const char* w : words)
      if (keyword(i++) != w) fail("expected '" + what + "', found '" + shown(0) + "'");
    if (size() > words.size())
      fail("unexpected '" + shown(words.size()) + "' after '" + what + "'");
  }

  /// Word i, cut short and made printable, for messages.
  std::string shown(std::size_t i) const {
    std::string s(i < words_.size() ? words_[i].substr(0, 40) : std::string_view());
    for (char& c : s)
      if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
    return s;
  }

 private:
  std::string_view rest_;
  const std::string& name_;
  std::size_t number_ = 0;
  std::vector<std::string_view> words_;
};

enum class Number { kOk, kMalformed, kTooLarge };

/// A coordinate: a decimal number (a leading '+' allowed), nan or inf. A finite number beyond
/// kMaxCoordinate (or beyond double) is kTooLarge.
Number parse_coordinate(std::string_view s, double& v) {
  const NumberText read = read_number(s, v);
  if (read == NumberText::not_a_number) return Number::kMalformed;
  if (read == NumberText::too_large) return Number::kTooLarge;
  return beyond_max_coordinate(v) ? Number::kTooLarge : Number::kOk;
}

TriangleMesh read_ascii(std::string_view bytes, const std::string& name,
                        const CancelToken* cancel) {
  CancelPoll poll(cancel);
  StlLines lines(bytes, name);
  // A guess at the count, for the vertex table: about 250 bytes a facet.
  StlMesh mesh(bytes.size() / 250, cancel);
  std::size_t solids = 0;
  while (lines.next()) {
    if (lines.keyword(0) != "solid")
      lines.fail(solids == 0 ? "not an STL file: expected 'solid', found '" + lines.shown(0) + "'"
                             : "expected 'solid' or the end of the file after 'endsolid', "
                               "found '" +
                                   lines.shown(0) + "'");
    ++solids;
    while (true) {
      if (!lines.next()) lines.fail_at_end("'facet normal' or 'endsolid'");
      const std::string k = lines.keyword(0);
      if (k == "endsolid") break;
      if (k == "color") continue;  // some exporters colour their solids
      if (k != "facet" || lines.keyword(1) != "normal")
        lines.fail("expected 'facet normal' or 'endsolid', found '" + lines.shown(0) + "'");
      if (lines.size() != 5) lines.fail("'facet normal' needs 3 numbers");
      poll.tick();
      lines.expect({"outer", "loop"}, "outer loop");
      Vec3d corners[3];
      for (Vec3d& c : corners) {
        if (!lines.next()) lines.fail_at_end("'vertex'");
        if (lines.keyword(0) != "vertex")
          lines.fail("expected 'vertex' (a facet has 3), found '" + lines.shown(0) + "'");
        if (lines.size() != 4)
          lines.fail("a vertex needs 3 coordinates, found " + std::to_string(lines.size() - 1));
        for (int a = 0; a < 3; ++a) {
          const Number n = parse_coordinate(lines.word(1 + a), c[a]);
          if (n == Number::kMalformed) lines.fail("'" + lines.shown(1 + a) + "' is not a number");
          if (n == Number::kTooLarge)
            lines.fail("coordinate " + lines.shown(1 + a) +
                       " is beyond the largest coordinate magnitude allowed (" +
                       number_text(kMaxCoordinate) + ")");
        }
      }
      lines.expect({"endloop"}, "endloop");
      lines.expect({"endfacet"}, "endfacet");
      mesh.add(corners);
    }
  }
  return mesh.finish(name);
}

/// ASCII STL starts with "solid" (after blanks) and is text: no NUL or other control bytes in
/// its first 512 bytes. (A binary header may start with "solid" too; its count and triangles
/// are not text.)
bool looks_ascii(std::string_view bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && (is_blank(bytes[i]) || bytes[i] == '\n'))
    ++i;
  if (bytes.size() - i < 5) return false;
  std::string head(bytes.substr(i, 5));
  for (char& c : head)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  if (head != "solid") return false;
  for (char c : bytes.substr(0, 512))
    if (static_cast<unsigned char>(c) < 32 && !is_blank(c) && c != '\n') return false;
  return true;
}

}  // namespace

TriangleMesh read_stl_buffer(std::string_view bytes, const std::string& name,
                             const CancelToken* cancel) {
  throw_if_cancelled(cancel);
  if (bytes.empty()) throw MeshFileError(name, "file is empty");
  // Binary by its size first: many binary files' headers start with "solid".
  if (bytes.size() >= kBodyOffset &&
      bytes.size() - kBodyOffset == kRecordBytes * std::uint64_t{load_uint32_le(bytes.data() + 80)})
    return read_binary(bytes, name, cancel);
  if (looks_ascii(bytes)) return read_ascii(bytes, name, cancel);
  if (bytes.size() < kBodyOffset)
    throw ParseError::ends_at(name, bytes.size(),
                              "inside the 84-byte header of a binary STL (and it is not ASCII "
                              "STL: it does not start with 'solid')");
  return read_binary(bytes, name, cancel);
}

TriangleMesh read_stl_file(const std::string& path, const CancelToken* cancel) {
  throw_if_cancelled(cancel);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw MeshFileError(path, "is a directory, not a mesh file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MeshFileError(path, "cannot open file");
  // Read piece by piece into one growing buffer: a regular file's size is known up front, a
  // pipe's is not.
  std::string bytes;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec) bytes.reserve(static_cast<std::size_t>(size));
  constexpr std::size_t kPiece = std::size_t{4} << 20;  // a cancel poll between pieces
  std::unique_ptr<char[]> piece(new char[kPiece]);
  while (in.read(piece.get(), kPiece) || in.gcount() > 0) {
    throw_if_cancelled(cancel);
    bytes.append(piece.get(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw MeshFileError(path, "read error");
  return read_stl_buffer(bytes, path, cancel);
}

}  // namespace sketch
