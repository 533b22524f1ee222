// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: arbitrary bytes as a PLY or an STL file (SKETCH_FUZZ_PLY, SKETCH_FUZZ_STL),
// the readers that take the whole file as a buffer. Reading either succeeds or throws
// MeshFileError (any other exception, a crash or a sanitizer report is a finding); a mesh that
// reads passes check_mesh.
#include <cstdint>
#include <string_view>

#include "mesh_check.h"
#if defined(SKETCH_FUZZ_PLY)
#include "sketch/mesh/ply_file.h"
#elif defined(SKETCH_FUZZ_STL)
#include "sketch/mesh/stl_file.h"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
#if defined(SKETCH_FUZZ_PLY)
    check_mesh(sketch::read_ply_buffer(bytes, "fuzz.ply"));
#elif defined(SKETCH_FUZZ_STL)
    check_mesh(sketch::read_stl_buffer(bytes, "fuzz.stl"));
#endif
  } catch (const sketch::MeshFileError&) {
  }
  return 0;
}
