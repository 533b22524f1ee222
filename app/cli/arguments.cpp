// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli/arguments.h"

#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include "sketch/io/number_text.h"

namespace sketch::cli {

Arguments::Arguments(const std::vector<std::string>& args, const std::set<std::string>& options,
                     const std::set<std::string>& flags) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0) {
      positional_.push_back(a);
      continue;
    }
    const std::string name = a.substr(2);
    if (flags.count(name)) {
      flags_.insert(name);
    } else if (options.count(name)) {
      if (i + 1 >= args.size()) throw UsageError("option " + a + " needs a value");
      values_[name].push_back(args[++i]);
    } else {
      throw UsageError("unknown option " + a);
    }
  }
}

std::optional<std::string> Arguments::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  if (it->second.size() > 1) throw UsageError("option --" + name + " given more than once");
  return it->second.front();
}

std::string Arguments::required(const std::string& name) const {
  auto v = value(name);
  if (!v) throw UsageError("missing required option --" + name);
  return *v;
}

std::vector<std::string> Arguments::values(const std::string& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

namespace {

/// The whole of `text` as a finite number, or nothing.
std::optional<double> finite_number(const std::string& text) {
  double v = 0;
  if (read_number(text, v) != NumberText::ok || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

double parse_number(const std::string& text, const std::string& what) {
  if (const auto v = finite_number(text)) return *v;
  throw UsageError(what + " '" + text + "' is not a number");
}

double parse_positive(const std::string& name, const std::string& text) {
  if (const auto v = finite_number(text); v && *v > 0) return *v;
  throw UsageError("--" + name + " must be a positive number, not '" + text + "'");
}

Vec3d parse_point(const std::string& option, const std::string& text) {
  std::istringstream s(text);
  double v[3];
  for (double& x : v)
    if (!(s >> x) || !std::isfinite(x))
      throw UsageError("--" + option + " needs three numbers 'x y z', got '" + text + "'");
  std::string rest;
  if (s >> rest)
    throw UsageError("--" + option + " needs three numbers 'x y z', got '" + text + "'");
  return {v[0], v[1], v[2]};
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace sketch::cli
