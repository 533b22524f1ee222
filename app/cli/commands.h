// sketch3d-cli subcommands. Each returns the process exit status; UsageError and
// MeshFileError escaping them become exit status 2 in main.
#pragma once

#include <string>
#include <vector>

namespace sketch::cli {

int run_raycast(const std::vector<std::string>& args);
int run_info(const std::vector<std::string>& args);

}  // namespace sketch::cli
