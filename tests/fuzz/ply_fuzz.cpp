// libFuzzer target: arbitrary bytes as a PLY file. Reading either succeeds or throws
// MeshFileError (any other exception, a crash or a sanitizer report is a finding); a mesh that
// reads passes check_mesh.
#include <cstdint>
#include <string_view>

#include "mesh_check.h"
#include "sketch/mesh/ply_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    check_mesh(sketch::read_ply_buffer(bytes, "fuzz.ply"));
  } catch (const sketch::MeshFileError&) {
  }
  return 0;
}
