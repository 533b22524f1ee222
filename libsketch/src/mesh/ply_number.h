// SPDX-License-Identifier: BSD-3-Clause
// Internal to the PLY reader: the scalar types a PLY file may declare, decoding them from raw
// bytes in either byte order, and parsing them from ASCII tokens.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string_view>
#include <system_error>
#include <type_traits>

namespace sketch::ply {

enum class Type : std::uint8_t {
  kInt8,
  kUint8,
  kInt16,
  kUint16,
  kInt32,
  kUint32,
  kFloat32,
  kFloat64
};

/// The type named `name` in a property line: char uchar short ushort int uint float double or
/// their aliases int8 uint8 int16 uint16 int32 uint32 float32 float64.
inline std::optional<Type> parse_type(std::string_view name) {
  struct Entry {
    std::string_view name;
    Type type;
  };
  static constexpr Entry kNames[] = {
      {"char", Type::kInt8},      {"int8", Type::kInt8},       {"uchar", Type::kUint8},
      {"uint8", Type::kUint8},    {"short", Type::kInt16},     {"int16", Type::kInt16},
      {"ushort", Type::kUint16},  {"uint16", Type::kUint16},   {"int", Type::kInt32},
      {"int32", Type::kInt32},    {"uint", Type::kUint32},     {"uint32", Type::kUint32},
      {"float", Type::kFloat32},  {"float32", Type::kFloat32}, {"double", Type::kFloat64},
      {"float64", Type::kFloat64}};
  for (const Entry& e : kNames)
    if (e.name == name) return e.type;
  return std::nullopt;
}

inline const char* type_name(Type t) {
  switch (t) {
    case Type::kInt8:
      return "char";
    case Type::kUint8:
      return "uchar";
    case Type::kInt16:
      return "short";
    case Type::kUint16:
      return "ushort";
    case Type::kInt32:
      return "int";
    case Type::kUint32:
      return "uint";
    case Type::kFloat32:
      return "float";
    case Type::kFloat64:
      return "double";
  }
  return "?";
}

inline constexpr std::size_t size_of(Type t) {
  switch (t) {
    case Type::kInt8:
    case Type::kUint8:
      return 1;
    case Type::kInt16:
    case Type::kUint16:
      return 2;
    case Type::kInt32:
    case Type::kUint32:
    case Type::kFloat32:
      return 4;
    case Type::kFloat64:
      return 8;
  }
  return 1;
}

inline constexpr bool is_integer(Type t) {
  return t != Type::kFloat32 && t != Type::kFloat64;
}
inline constexpr bool is_signed(Type t) {
  return t == Type::kInt8 || t == Type::kInt16 || t == Type::kInt32;
}

// ---- Binary decoding: memcpy out of the buffer (no alignment assumed), then swap if the file's
// byte order is not the machine's.

inline constexpr std::uint16_t byte_swap(std::uint16_t v) {
  return static_cast<std::uint16_t>((v >> 8) | (v << 8));
}
inline constexpr std::uint32_t byte_swap(std::uint32_t v) {
  return (v >> 24) | ((v >> 8) & 0xff00u) | ((v << 8) & 0xff0000u) | (v << 24);
}
inline constexpr std::uint64_t byte_swap(std::uint64_t v) {
  return (std::uint64_t{byte_swap(static_cast<std::uint32_t>(v))} << 32) |
         byte_swap(static_cast<std::uint32_t>(v >> 32));
}

template <std::size_t N>
using UintOfSize = std::conditional_t<
    N == 1, std::uint8_t,
    std::conditional_t<N == 2, std::uint16_t,
                       std::conditional_t<N == 4, std::uint32_t, std::uint64_t>>>;

/// The T stored at p; Swap reverses its bytes first.
template <typename T, bool Swap>
inline T load(const char* p) {
  using U = UintOfSize<sizeof(T)>;
  U u;
  std::memcpy(&u, p, sizeof u);
  if constexpr (Swap && sizeof(T) > 1) u = byte_swap(u);
  return std::bit_cast<T>(u);
}

/// f(value) for the PLY scalar of type t at p, loaded as its own C++ type.
template <bool Swap, typename F>
inline auto with_scalar(Type t, const char* p, F&& f) {
  switch (t) {
    case Type::kInt8:
      return f(load<std::int8_t, Swap>(p));
    case Type::kUint8:
      return f(load<std::uint8_t, Swap>(p));
    case Type::kInt16:
      return f(load<std::int16_t, Swap>(p));
    case Type::kUint16:
      return f(load<std::uint16_t, Swap>(p));
    case Type::kInt32:
      return f(load<std::int32_t, Swap>(p));
    case Type::kUint32:
      return f(load<std::uint32_t, Swap>(p));
    case Type::kFloat32:
      return f(load<float, Swap>(p));
    case Type::kFloat64:
      break;
  }
  return f(load<double, Swap>(p));
}

/// Any PLY scalar at p, as a double (exact for every type but float64, which is itself).
template <bool Swap>
inline double load_double(Type t, const char* p) {
  return with_scalar<Swap>(t, p, [](auto v) { return static_cast<double>(v); });
}

/// An integer PLY scalar at p (t must be an integer type; float types give 0).
template <bool Swap>
inline std::int64_t load_integer(Type t, const char* p) {
  return with_scalar<Swap>(t, p, [](auto v) -> std::int64_t {
    if constexpr (std::is_floating_point_v<decltype(v)>)
      return 0;
    else
      return static_cast<std::int64_t>(v);
  });
}

}  // namespace sketch::ply
