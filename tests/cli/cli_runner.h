// SPDX-License-Identifier: GPL-3.0-or-later
// Running sketch3d-cli from tests: exit status, stdout and stderr, and scratch files.
#pragma once

#include <filesystem>
#include <string>

namespace sketch::testing {

struct CliResult {
  int status;  ///< exit status, or 128 + signal number when killed by a signal
  std::string out;
  std::string err;
};

/// Runs `sketch3d-cli ARGS` (ARGS is passed to /bin/sh; quote paths).
CliResult run_cli(const std::string& args);

/// A fresh scratch directory for one test, removed when the object goes away.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::filesystem::path file(const std::string& name) const { return path_ / name; }
  std::string write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

std::string read_text(const std::filesystem::path& path);

}  // namespace sketch::testing
