// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: arbitrary bytes as an OBJ file (SKETCH_FUZZ_OBJ) or an OFF file
// (SKETCH_FUZZ_OFF). Reading either succeeds or throws MeshFileError (any other exception, a
// crash or a sanitizer report is a finding); a mesh that reads passes check_mesh.
#include <cstdint>
#include <sstream>
#include <string>

#include "mesh_check.h"
#include "sketch/mesh/obj_file.h"
#include "sketch/mesh/off_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
#if defined(SKETCH_FUZZ_OBJ)
    check_mesh(sketch::read_obj(in, "fuzz.obj"));
#else
    check_mesh(sketch::read_off(in, "fuzz.off"));
#endif
  } catch (const sketch::MeshFileError&) {
  }
  return 0;
}
