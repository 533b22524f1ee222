// libFuzzer target: arbitrary bytes as an OBJ file. Reading either succeeds or throws
// MeshFileError (any other exception, a crash or a sanitizer report is a finding); a mesh that
// reads has every triangle on vertices it has.
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_common.h"
#include "sketch/obj_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  sketch::TriangleMesh mesh;
  try {
    mesh = sketch::read_obj(in, "fuzz.obj");
  } catch (const sketch::MeshFileError&) {
    return 0;
  }
  for (const auto& t : mesh.triangles)
    for (std::uint32_t i : t)
      FUZZ_CHECK(i < mesh.positions.size());
  return 0;
}
