// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/io/number_text.h"

#include <algorithm>
#include <cmath>

namespace sketch {
namespace {

/// For a well-formed decimal number that from_chars found out of range: whether it is too
/// small (its first nonzero digit, shifted by the exponent, lies below the units).
bool below_one(std::string_view s) {
  const std::size_t e = std::min(s.find_first_of("eE"), s.size());
  const std::string_view mantissa = s.substr(0, e);
  const std::size_t point = std::min(mantissa.find('.'), mantissa.size());
  const std::size_t first = mantissa.find_first_of("123456789");
  if (first == std::string_view::npos) return true;  // zero is never out of range
  long long power = first < point ? static_cast<long long>(point - first) - 1
                                  : static_cast<long long>(point) - static_cast<long long>(first);
  if (e < s.size()) {
    std::string_view exponent = s.substr(e + 1);
    if (!exponent.empty() && exponent[0] == '+') exponent.remove_prefix(1);
    long long x = 0;
    const auto [p, ec] = std::from_chars(exponent.data(), exponent.data() + exponent.size(), x);
    if (ec == std::errc::result_out_of_range) x = exponent[0] == '-' ? -(1LL << 62) : 1LL << 62;
    power = x < 0 ? std::max(power + x, -(1LL << 62)) : std::min(power + x, 1LL << 62);
  }
  return power < 0;
}

/// The same for a hexadecimal mantissa (no 0x) with a binary exponent after 'p'.
bool below_one_hex(std::string_view s) {
  const std::size_t e = std::min(s.find_first_of("pP"), s.size());
  if (e == s.size()) return false;  // no exponent: at most the digits' own size, never tiny
  return s.size() > e + 1 && s[e + 1] == '-';
}

template <typename F>
NumberText read_floating(std::string_view text, F& value) {
  if (text.size() > 1 && text[0] == '+' && text[1] != '-') text.remove_prefix(1);
  const bool negative = !text.empty() && text[0] == '-';
  std::string_view digits = negative ? text.substr(1) : text;
  const bool hex = digits.size() > 2 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X');
  if (hex) digits.remove_prefix(2);
  if (digits.empty() || digits[0] == '-' || digits[0] == '+') return NumberText::not_a_number;
  const char* end = digits.data() + digits.size();
  F magnitude = 0;
  const auto [p, ec] = std::from_chars(digits.data(), end, magnitude,
                                       hex ? std::chars_format::hex : std::chars_format::general);
  if (p != end) return NumberText::not_a_number;
  if (ec == std::errc::result_out_of_range) {
    if (!(hex ? below_one_hex(digits) : below_one(digits))) return NumberText::too_large;
    magnitude = 0;
  } else if (ec != std::errc()) {
    return NumberText::not_a_number;
  } else if (std::isinf(magnitude) && digits[0] != 'i' && digits[0] != 'I') {
    return NumberText::too_large;  // some from_chars give infinity for a hexadecimal overflow
  }
  value = negative ? -magnitude : magnitude;
  return NumberText::ok;
}

}  // namespace

NumberText read_number(std::string_view text, double& value) {
  return read_floating(text, value);
}
NumberText read_number(std::string_view text, float& value) {
  return read_floating(text, value);
}

}  // namespace sketch
