// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli_runner.h"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

namespace sketch::testing {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

CliResult run_cli(const std::string& args) {
  const ScratchDir dir;
  const std::string out = dir.file("stdout").string(), err = dir.file("stderr").string();
  const std::string command =
      std::string("'") + SKETCH_CLI + "' " + args + " >'" + out + "' 2>'" + err + "'";
  const int raw = std::system(command.c_str());
  int status = -1;
  if (WIFEXITED(raw)) status = WEXITSTATUS(raw);
  if (WIFSIGNALED(raw)) status = 128 + WTERMSIG(raw);
  return {status, read_text(out), read_text(err)};
}

ScratchDir::ScratchDir() {
  std::random_device rd;
  path_ = std::filesystem::temp_directory_path() / ("sketch3d-test-" + std::to_string(rd()));
  std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string ScratchDir::write(const std::string& name, const std::string& text) const {
  std::ofstream(file(name), std::ios::binary) << text;
  return file(name).string();
}

}  // namespace sketch::testing
