// SPDX-License-Identifier: BSD-3-Clause
// Internal to the PLY reader: the header (elements, their properties, the roles the reader
// gives them) and the wording of the reader's error messages.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "ply_number.h"
#include "sketch/io/number_text.h"
#include "sketch/mesh/mesh.h"
#include "sketch/mesh/mesh_file_error.h"

namespace sketch::ply {

enum class Format { kAscii, kBinaryLittleEndian, kBinaryBigEndian };

/// What the reader does with a property: x, y, z of the vertex element and the vertex index
/// list of the face element are read; everything else is skipped.
enum class Role : std::uint8_t { kSkip, kX, kY, kZ, kIndices };

struct Property {
  std::string name;
  Type type = Type::kFloat32;  ///< the value's type, or the item type of a list
  Type count_type = Type::kUint8;
  bool list = false;
  Role role = Role::kSkip;
  std::size_t line = 0;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::size_t line = 0;
  std::vector<Property> props;
  bool has_list = false;
  /// Bytes of one item in a binary body: exact without lists, the least possible with them
  /// (every list empty).
  std::size_t min_bytes = 0;
};

struct Header {
  Header() = default;
  Header(Header&&) = default;  // vertex and face point into elements: no copies
  Header(const Header&) = delete;
  Header& operator=(const Header&) = delete;

  Format format = Format::kAscii;
  std::vector<Element> elements;
  const Element* vertex = nullptr;
  const Element* face = nullptr;
  std::size_t body_offset = 0;  ///< first byte after the end_header line
  std::size_t body_line = 0;    ///< number of the line the body starts on
};

inline bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

/// At most 40 characters of s, other bytes than printable ASCII as '?', for messages.
inline std::string printable(std::string_view s) {
  std::string out(s.substr(0, 40));
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
  if (s.size() > 40) out += "...";
  return out;
}

[[noreturn]] inline void fail_at_line(const std::string& name, std::size_t line,
                                      const std::string& what) {
  throw ParseError::at_line(name, line, what);
}
[[noreturn]] inline void fail_at_byte(const std::string& name, std::size_t byte,
                                      const std::string& what) {
  throw ParseError::at_byte(name, byte, what);
}

/// "face 17 of 200"
inline std::string item_name(const Element& e, std::uint64_t item) {
  return e.name + " " + std::to_string(item) + " of " + std::to_string(e.count);
}

inline std::string number_text(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

/// NaN and infinities are kept (validation reports them); finite values beyond kMaxCoordinate
/// are refused.
inline bool beyond_max_coordinate(double v) {
  return std::abs(v) > kMaxCoordinate && std::isfinite(v);
}

inline std::string too_far(const Element& e, std::uint64_t item, const Property& prop,
                           const std::string& value) {
  return item_name(e, item) + ": " + prop.name + " = " + value +
         " is beyond the largest coordinate magnitude allowed (" + number_text(kMaxCoordinate) +
         ")";
}

inline std::string bad_index(const Element& e, std::uint64_t item, std::int64_t index,
                             std::uint64_t vertex_count) {
  if (index < 0)
    return item_name(e, item) + ": vertex index " + std::to_string(index) + " is negative";
  return item_name(e, item) + ": vertex index " + std::to_string(index) +
         " is out of range (the file has " + std::to_string(vertex_count) + " vertices)";
}

inline std::string negative_count(const Element& e, std::uint64_t item, const Property& prop,
                                  std::int64_t count) {
  return item_name(e, item) + ": list '" + prop.name + "' has a negative count (" +
         std::to_string(count) + ")";
}

inline int axis_of(Role r) {
  return static_cast<int>(r) - static_cast<int>(Role::kX);
}
inline bool is_axis(Role r) {
  return r == Role::kX || r == Role::kY || r == Role::kZ;
}

// ---- Header

inline void split_words(std::string_view line, std::vector<std::string_view>& words) {
  words.clear();
  std::size_t i = 0;
  while (true) {
    while (i < line.size() && is_space(line[i]))
      ++i;
    if (i == line.size()) return;
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i]))
      ++i;
    words.push_back(line.substr(start, i - start));
  }
}

inline Type property_type(std::string_view word, const std::string& name, std::size_t line) {
  const std::optional<Type> t = ply::parse_type(word);
  if (!t)
    fail_at_line(name, line,
                 "unknown property type '" + printable(word) +
                     "' (expected char, uchar, short, ushort, int, uint, float, double or "
                     "int8 ... float64)");
  return *t;
}

/// Parses the header lines up to end_header.
inline Header parse_header_lines(std::string_view bytes, const std::string& name) {
  Header h;
  std::size_t pos = 0;
  std::size_t line = 0;
  bool have_format = false;
  std::vector<std::string_view> words;
  while (true) {
    if (pos >= bytes.size()) {
      if (bytes.empty()) fail_at_line(name, 1, "empty file, expected a PLY header");
      fail_at_line(name, line, "file ends inside the header (no end_header line)");
    }
    const std::size_t newline = bytes.find('\n', pos);
    const bool terminated = newline != std::string_view::npos;
    const std::string_view text = bytes.substr(pos, (terminated ? newline : bytes.size()) - pos);
    pos = terminated ? newline + 1 : bytes.size();
    ++line;
    split_words(text, words);
    if (line == 1) {
      if (words.size() != 1 || words[0] != "ply")
        fail_at_line(name, line,
                     "not a PLY file: the first line is '" + printable(text) + "', expected 'ply'");
      continue;
    }
    if (words.empty()) continue;
    const std::string_view key = words[0];
    if (key == "end_header") {
      if (words.size() != 1) fail_at_line(name, line, "unexpected words after end_header");
      break;
    }
    if (!terminated) fail_at_line(name, line, "file ends inside the header (no end_header line)");
    if (key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      if (have_format) fail_at_line(name, line, "a second format line");
      if (words.size() != 3) fail_at_line(name, line, "expected 'format ENCODING 1.0'");
      if (words[1] == "ascii")
        h.format = Format::kAscii;
      else if (words[1] == "binary_little_endian")
        h.format = Format::kBinaryLittleEndian;
      else if (words[1] == "binary_big_endian")
        h.format = Format::kBinaryBigEndian;
      else
        fail_at_line(name, line,
                     "unknown format '" + printable(words[1]) +
                         "' (expected ascii, binary_little_endian or binary_big_endian)");
      if (words[2] != "1.0" && words[2] != "1")
        fail_at_line(name, line,
                     "unsupported PLY version '" + printable(words[2]) + "' (expected 1.0)");
      have_format = true;
    } else if (key == "element") {
      if (!have_format) fail_at_line(name, line, "element line before the format line");
      if (words.size() != 3) fail_at_line(name, line, "expected 'element NAME COUNT'");
      Element e;
      e.name = std::string(words[1]);
      e.line = line;
      if (read_number(words[2], e.count) != NumberText::ok)
        fail_at_line(
            name, line,
            "element count '" + printable(words[2]) + "' is not a non-negative 64-bit integer");
      h.elements.push_back(std::move(e));
    } else if (key == "property") {
      if (h.elements.empty()) fail_at_line(name, line, "property line before any element line");
      Property p;
      p.line = line;
      if (words.size() >= 2 && words[1] == "list") {
        if (words.size() != 5)
          fail_at_line(name, line, "expected 'property list COUNT_TYPE ITEM_TYPE NAME'");
        p.list = true;
        p.count_type = property_type(words[2], name, line);
        p.type = property_type(words[3], name, line);
        p.name = std::string(words[4]);
        if (!ply::is_integer(p.count_type))
          fail_at_line(name, line,
                       "list count type '" + std::string(words[2]) + "' is not an integer type");
      } else {
        if (words.size() != 3) fail_at_line(name, line, "expected 'property TYPE NAME'");
        p.type = property_type(words[1], name, line);
        p.name = std::string(words[2]);
      }
      h.elements.back().props.push_back(std::move(p));
    } else {
      fail_at_line(name, line, "unexpected header line '" + printable(text) + "'");
    }
  }
  if (!have_format) fail_at_line(name, line, "no format line before end_header");
  h.body_offset = pos;
  h.body_line = line + 1;
  return h;
}

/// Finds the vertex and face elements, gives x, y, z and the vertex index list their roles
/// and refuses element counts the rest of the file could not hold.
inline void resolve_header(Header& h, std::size_t file_size, const std::string& name) {
  for (Element& e : h.elements) {
    for (const Property& p : e.props) {
      e.has_list = e.has_list || p.list;
      e.min_bytes += ply::size_of(p.list ? p.count_type : p.type);
    }
    if (e.name == "vertex") {
      if (h.vertex) fail_at_line(name, e.line, "a second 'vertex' element");
      h.vertex = &e;
      for (const char* axis : {"x", "y", "z"}) {
        auto it = std::find_if(e.props.begin(), e.props.end(),
                               [axis](const Property& p) { return p.name == axis; });
        if (it == e.props.end())
          fail_at_line(name, e.line,
                       std::string("the vertex element has no '") + axis + "' property");
        if (it->list)
          fail_at_line(name, it->line,
                       std::string("vertex property '") + axis + "' is a list, expected a number");
        it->role = static_cast<Role>(static_cast<int>(Role::kX) + (axis[0] - 'x'));
      }
      // Indices are 32-bit: index 4294967295 is the largest there can be.
      if (e.count > (std::uint64_t{1} << 32))
        fail_at_line(name, e.line,
                     "vertex count " + std::to_string(e.count) + " is beyond 32-bit indices");
    } else if (e.name == "face") {
      if (h.face) fail_at_line(name, e.line, "a second 'face' element");
      h.face = &e;
      auto it = std::find_if(e.props.begin(), e.props.end(), [](const Property& p) {
        return p.name == "vertex_indices" || p.name == "vertex_index";
      });
      if (it == e.props.end())
        fail_at_line(name, e.line,
                     "the face element has no 'vertex_indices' (or 'vertex_index') list");
      if (!it->list) fail_at_line(name, it->line, "face property '" + it->name + "' is not a list");
      if (!ply::is_integer(it->type))
        fail_at_line(name, it->line,
                     "vertex indices of type '" + std::string(ply::type_name(it->type)) +
                         "': they must be of an integer type");
      it->role = Role::kIndices;
    }
  }
  if (!h.vertex) fail_at_line(name, h.body_line - 1, "no 'vertex' element in the header");

  // A count the file could not hold even if the element had the body to itself is refused
  // here, before anything is allocated for it. (A file cut short is found while reading, which
  // names where it ends.) Each item takes at least min_bytes in a binary body, and at least
  // one character and a separator per property in an ASCII one (the last value may lack the
  // separator).
  const bool ascii = h.format == Format::kAscii;
  const std::uint64_t body = file_size - h.body_offset;
  for (const Element& e : h.elements) {
    const std::uint64_t per_item = ascii ? 2 * std::uint64_t{e.props.size()} : e.min_bytes;
    if (per_item != 0 && e.count > (body + (ascii ? 1 : 0)) / per_item)
      fail_at_line(name, e.line,
                   "element '" + e.name + "' declares " + std::to_string(e.count) +
                       " items, more than the " + std::to_string(body) +
                       " bytes after the header could hold");
  }
}

/// How many triangles to reserve for the face element: its count, but no more than the body
/// could hold if every face were a triangle.
inline std::size_t triangle_reservation(const Header& h, std::size_t file_size) {
  if (!h.face) return 0;
  const Element& f = *h.face;
  std::size_t per_triangle = 0;
  for (const Property& p : f.props)
    per_triangle += h.format == Format::kAscii ? 2 : ply::size_of(p.list ? p.count_type : p.type);
  for (const Property& p : f.props)
    if (p.role == Role::kIndices)
      per_triangle += 3 * (h.format == Format::kAscii ? 2 : ply::size_of(p.type));
  return static_cast<std::size_t>(
      std::min<std::uint64_t>(f.count, (file_size - h.body_offset) / per_triangle + 1));
}

/// Parses and checks the header of the PLY file held in `bytes`.
inline Header parse_header(std::string_view bytes, const std::string& name) {
  Header h = parse_header_lines(bytes, name);
  resolve_header(h, bytes.size(), name);
  return h;
}

}  // namespace sketch::ply
