// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: arbitrary bytes as a 3D Slicer markups file (first byte even) or a MeshLab
// PickPoints file (odd), imported onto a small sphere (import_markups_text,
// import_pickpoints_text). An import either succeeds or throws ParseError (anything else, a
// crash or a sanitizer report is a finding). A failed import leaves the document exactly as it
// was; a successful one gives a document whose ids are unique and below next_id, whose points
// are finite, and which saves and loads back to the same text.
#include <cmath>
#include <cstdint>
#include <memory>
#include <set>
#include <string>

#include "fuzz_common.h"
#include "sketch/document/document.h"
#include "sketch/document/interop.h"

namespace {

using namespace sketch;

/// A UV sphere of radius 1 (12 rings, 24 segments), the scene of the fuzzed imports.
std::shared_ptr<const TriangleMesh> sphere() {
  auto m = std::make_shared<TriangleMesh>();
  const int rings = 12, segments = 24;
  m->positions.push_back({0, 0, 1});
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double t = M_PI * i / rings, p = 2 * M_PI * j / segments;
      m->positions.push_back({static_cast<float>(std::sin(t) * std::cos(p)),
                              static_cast<float>(std::sin(t) * std::sin(p)),
                              static_cast<float>(std::cos(t))});
    }
  m->positions.push_back({0, 0, -1});
  auto at = [&](int i, int j) {
    return static_cast<std::uint32_t>(1 + (i - 1) * segments + j % segments);
  };
  const auto last = static_cast<std::uint32_t>(m->positions.size() - 1);
  for (int j = 0; j < segments; ++j) {
    m->triangles.push_back({0, at(1, j), at(1, j + 1)});
    m->triangles.push_back({at(rings - 1, j), last, at(rings - 1, j + 1)});
  }
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      m->triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m->triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return m;
}

struct World {
  Document document;
  Scene scene;
  World() {
    document.meshes.push_back({"/fuzz/sphere.off", AffineTransform::identity(), "", nullptr});
    document.categories.push_back({"bone", {}, ""});
    scene = make_scene(document, {sphere()});
  }
};

bool finite(const Vec3d& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void check_imported(const Document& d) {
  std::set<int> ids;
  auto add = [&](const AnnotationInfo& info) {
    FUZZ_CHECK(info.id >= 1 && info.id < d.next_id);
    FUZZ_CHECK(ids.insert(info.id).second);
    FUZZ_CHECK(info.category.empty() || d.category(info.category) != nullptr);
  };
  for (const SurfaceCurve& c : d.curves) {
    add(c.info);
    for (const SurfaceHit& h : c.path.points)
      FUZZ_CHECK(finite(h.point) && finite(h.normal));
  }
  for (const Markup& m : d.markups) {
    add(m.info);
    for (const ControlPoint& p : m.points)
      if (p.position) FUZZ_CHECK(finite(p.position->point) && finite(p.position->normal));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static World world;
  if (size == 0) return 0;
  const bool pickpoints = data[0] % 2 == 1;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  Document d = world.document;
  const std::string before = document_to_json(d, "/fuzz");
  try {
    if (pickpoints)
      (void)import_pickpoints_text(d, world.scene, text, "fuzz.pp");
    else
      (void)import_markups_text(d, world.scene, text, "fuzz.mrk.json");
  } catch (const ParseError&) {
    FUZZ_CHECK(document_to_json(d, "/fuzz") == before);  // nothing half-imported
    return 0;
  }
  check_imported(d);
  const std::string saved = document_to_json(d, "/fuzz");
  Document again;
  try {
    again = document_from_json(saved, "saved.sketch.json", "/fuzz");
  } catch (const ParseError& e) {
    std::fprintf(stderr, "an imported document does not load: %s\n", e.what());
    FUZZ_CHECK(!"imported document loads");
  }
  FUZZ_CHECK(document_to_json(again, "/fuzz") == saved);
  return 0;
}
