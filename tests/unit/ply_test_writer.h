// SPDX-License-Identifier: BSD-3-Clause
// Writes small PLY files in memory for the PLY reader's tests: the same elements as ASCII,
// binary little endian or binary big endian.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace sketch::ply_test {

enum class Encoding { kAscii, kLittle, kBig };
inline constexpr Encoding kEncodings[] = {Encoding::kAscii, Encoding::kLittle, Encoding::kBig};

inline const char* encoding_name(Encoding e) {
  return e == Encoding::kAscii ? "ascii" : e == Encoding::kLittle ? "little" : "big";
}

struct TestProperty {
  TestProperty(std::string type_, std::string name_, std::string count_type_ = "")
      : type(std::move(type_)), name(std::move(name_)), count_type(std::move(count_type_)) {}
  std::string type;  ///< value type, or item type of a list
  std::string name;
  std::string count_type;  ///< empty for a scalar
};

/// One element; each item is its values in file order, a list being its count then its items.
struct TestElement {
  std::string name;
  std::vector<TestProperty> props;
  std::vector<std::vector<double>> items;
};

inline bool is_float_type(const std::string& t) {
  return t == "float" || t == "double" || t == "float32" || t == "float64";
}

/// Appends v as a `type` in the byte order of `enc` (binary) or as text (ASCII).
inline void put(std::string& out, const std::string& type, double v, Encoding enc) {
  if (enc == Encoding::kAscii) {
    char text[64];
    if (is_float_type(type)) {
      const double d = (type == "float" || type == "float32") ? double(float(v)) : v;
      std::snprintf(text, sizeof text, "%.17g", d);
    } else {
      std::snprintf(text, sizeof text, "%lld", static_cast<long long>(v));
    }
    if (!out.empty() && out.back() != '\n') out += ' ';
    out += text;
    return;
  }
  unsigned char b[8];
  std::size_t n = 0;
  auto store = [&](auto x) {
    n = sizeof x;
    std::memcpy(b, &x, n);
  };
  const auto i = static_cast<long long>(v);
  if (type == "char" || type == "int8")
    store(static_cast<std::int8_t>(i));
  else if (type == "uchar" || type == "uint8")
    store(static_cast<std::uint8_t>(i));
  else if (type == "short" || type == "int16")
    store(static_cast<std::int16_t>(i));
  else if (type == "ushort" || type == "uint16")
    store(static_cast<std::uint16_t>(i));
  else if (type == "int" || type == "int32")
    store(static_cast<std::int32_t>(i));
  else if (type == "uint" || type == "uint32")
    store(static_cast<std::uint32_t>(i));
  else if (type == "float" || type == "float32")
    store(static_cast<float>(v));
  else if (type == "double" || type == "float64")
    store(v);
  else
    ADD_FAILURE() << "test writes no type " << type;
  const bool little_host = std::endian::native == std::endian::little;
  if ((enc == Encoding::kLittle) != little_host) std::reverse(b, b + n);
  out.append(reinterpret_cast<const char*>(b), n);
}

inline std::string header(const std::vector<TestElement>& elements, Encoding enc,
                          const char* eol = "\n") {
  std::string h = std::string("ply") + eol + "format " +
                  (enc == Encoding::kAscii    ? "ascii"
                   : enc == Encoding::kLittle ? "binary_little_endian"
                                              : "binary_big_endian") +
                  " 1.0" + eol + "comment written by ply_file_test" + eol;
  for (const TestElement& e : elements) {
    h += "element " + e.name + " " + std::to_string(e.items.size()) + eol;
    for (const TestProperty& p : e.props) {
      if (p.count_type.empty())
        h += "property " + p.type + " " + p.name + eol;
      else
        h += "property list " + p.count_type + " " + p.type + " " + p.name + eol;
    }
  }
  return h + "end_header" + eol;
}

inline std::string body(const std::vector<TestElement>& elements, Encoding enc) {
  std::string out;
  for (const TestElement& e : elements) {
    for (const std::vector<double>& item : e.items) {
      std::size_t k = 0;
      for (const TestProperty& p : e.props) {
        if (p.count_type.empty()) {
          put(out, p.type, item.at(k++), enc);
          continue;
        }
        const double count = item.at(k++);
        put(out, p.count_type, count, enc);
        for (int j = 0; j < static_cast<int>(count); ++j)
          put(out, p.type, item.at(k++), enc);
      }
      if (enc == Encoding::kAscii) out += '\n';
    }
  }
  return out;
}

inline std::string make_ply(const std::vector<TestElement>& elements, Encoding enc) {
  return header(elements, enc) + body(elements, enc);
}

inline TestElement vertices(const std::vector<std::vector<double>>& xyz,
                            const std::string& type = "float") {
  return {"vertex", {{type, "x"}, {type, "y"}, {type, "z"}}, xyz};
}
inline TestElement faces(const std::vector<std::vector<double>>& lists,
                         const std::string& count = "uchar", const std::string& index = "int") {
  return {"face", {{index, "vertex_indices", count}}, lists};
}

/// A unit cube of 8 vertices and 6 quads.
inline std::vector<TestElement> cube() {
  return {
      vertices(
          {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}),
      faces({{4, 0, 3, 2, 1},
             {4, 4, 5, 6, 7},
             {4, 0, 1, 5, 4},
             {4, 2, 3, 7, 6},
             {4, 1, 2, 6, 5},
             {4, 0, 4, 7, 3}})};
}

}  // namespace sketch::ply_test
