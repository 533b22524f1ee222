// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: arbitrary bytes as a camera.json file (camera_from_json). Parsing either
// succeeds or throws std::invalid_argument (any other exception, a crash or a sanitizer report
// is a finding). A camera that parses passes check_camera, and camera_to_json of it parses back
// to the same camera, field for field, and writes the same text again.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "camera_check.h"
#include "sketch/camera/camera_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  sketch::Camera camera;
  try {
    camera = sketch::camera_from_json(text, "fuzz.json");
  } catch (const sketch::ParseError&) {
    return 0;
  }
  check_camera(camera);

  const std::string saved = sketch::camera_to_json(camera);
  sketch::Camera again;
  try {
    again = sketch::camera_from_json(saved, "saved.json");
  } catch (const sketch::ParseError& e) {
    std::fprintf(stderr, "a saved camera does not load: %s\n%s", e.what(), saved.c_str());
    FUZZ_CHECK(!"saved camera loads");
  }
  FUZZ_CHECK(same_camera(camera, again));
  FUZZ_CHECK(sketch::camera_to_json(again) == saved);
  return 0;
}
