// SPDX-License-Identifier: BSD-3-Clause
// Reading a number from text: the one number parser of every reader (meshes, strokes, rays,
// the command line). The whole text must be the number. Decimal as std::from_chars reads it
// ("nan" and "inf" are numbers: callers that refuse them say so), with one leading '+'
// allowed; floating point also in hexadecimal with a 0x prefix ("-0x1.8p3"), so exact values
// can be written. Never depends on the locale.
#pragma once

#include <charconv>
#include <concepts>
#include <string_view>
#include <system_error>

namespace sketch {

enum class NumberText {
  ok,
  not_a_number,  ///< empty, a stray character, or not a number at all
  too_large,     ///< a well-formed number outside the type's range
};

/// A floating-point number too small for the type reads as (signed) zero, as strtod gives;
/// only numbers too large are too_large.
NumberText read_number(std::string_view text, double& value);
NumberText read_number(std::string_view text, float& value);

/// Integers: decimal only; a negative number for an unsigned type is not_a_number.
template <std::integral T>
NumberText read_number(std::string_view text, T& value) {
  if (text.size() > 1 && text[0] == '+' && text[1] != '-') text.remove_prefix(1);
  const char* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(text.data(), end, value);
  if (ec == std::errc::result_out_of_range && p == end) return NumberText::too_large;
  if (ec != std::errc() || p != end) return NumberText::not_a_number;
  return NumberText::ok;
}

}  // namespace sketch
