// sketch3d-cli: the headless face of sketch3d. No X server, no Qt.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "sketch/off_file.h"

namespace {

constexpr const char* kUsage =
    "usage: sketch3d-cli COMMAND [OPTIONS]\n"
    "\n"
    "commands:\n"
    "  raycast --mesh M --rays R [--out H] [--builder sah|median] [--any-hit]\n"
    "      cast rays ('ox oy oz dx dy dz' a line) at a mesh; one line per ray:\n"
    "      '1 t triangle b1 b2' for a hit, '0 -1 -1 0 0' for a miss ('1'/'0' with --any-hit)\n"
    "  info --mesh M\n"
    "      triangle count, bounds and BVH statistics for both builders\n"
    "\n"
    "meshes: .ply .obj .stl .vtp .vtk .off\n";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  try {
    if (command == "raycast") return sketch::cli::run_raycast(args);
    if (command == "info") return sketch::cli::run_info(args);
    std::fprintf(stderr, "sketch3d-cli: unknown command '%s'\n\n%s", command.c_str(), kUsage);
    return 2;
  } catch (const sketch::cli::UsageError& e) {
    std::fprintf(stderr, "sketch3d-cli %s: %s\n", command.c_str(), e.what());
    return 2;
  } catch (const sketch::MeshFileError& e) {
    std::fprintf(stderr, "sketch3d-cli %s: %s\n", command.c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sketch3d-cli %s: error: %s\n", command.c_str(), e.what());
    return 1;
  }
}
