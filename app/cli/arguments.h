// SPDX-License-Identifier: GPL-3.0-or-later
// Command-line arguments of sketch3d-cli subcommands: --name value options and flags.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "sketch/geometry/vec.h"

namespace sketch::cli {

/// Bad usage or bad input: printed as "sketch3d-cli: <message>", exit status 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `text` as a finite number, or UsageError "<what> '<text>' is not a number".
double parse_number(const std::string& text, const std::string& what);
/// `text` as a finite number > 0 for option --`name`, or UsageError "--<name> must be a positive
/// number, not '<text>'".
double parse_positive(const std::string& name, const std::string& text);
/// `text` as a point "x y z" (three finite numbers) for option --`option`, or UsageError
/// "--<option> needs three numbers 'x y z', got '<text>'".
Vec3d parse_point(const std::string& option, const std::string& text);
/// Whether `s` ends with `tail` (file extensions: ".csv", ".vtp").
bool ends_with(const std::string& s, const std::string& tail);

class Arguments {
 public:
  /// `options` take a value (may repeat), `flags` take none; anything else is an error.
  Arguments(const std::vector<std::string>& args, const std::set<std::string>& options,
            const std::set<std::string>& flags);

  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  std::optional<std::string> value(const std::string& name) const;
  std::string required(const std::string& name) const;
  std::vector<std::string> values(const std::string& name) const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::vector<std::string>> values_;
  std::set<std::string> flags_;
  std::vector<std::string> positional_;
};

}  // namespace sketch::cli
