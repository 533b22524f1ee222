// SPDX-License-Identifier: GPL-3.0-or-later
// sketch3d-cli region DOC [--mesh M]... [--id N] [--inside-only] --out F.vtp|F.ply|F.obj:
// the mesh cut along a closed curve, with per-face `region` and `source_triangle`.
#include <cstdio>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/mesh_setup.h"
#include "sketch/annotations/region_export.h"

namespace sketch::cli {
namespace {

/// A closed curve of the document on a mesh: its id, path and region side.
struct ClosedCurve {
  int id;
  SurfacePath path;
  RegionSide side;
};

std::vector<ClosedCurve> closed_curves(const Document& doc, const Scene& scene) {
  std::vector<ClosedCurve> out;
  auto on_mesh = [&](const SurfacePath& p) {
    return !p.points.empty() && p.points[0].surface >= 0 &&
           p.points[0].surface < scene.surface_count() &&
           scene.kind(p.points[0].surface) == SurfaceKind::mesh;
  };
  for (const DrawnStroke& s : doc.strokes) {
    if (!s.closed || s.paths.size() != 1 || !on_mesh(s.paths[0])) continue;
    out.push_back({s.info.id, s.paths[0], s.region.value_or(RegionSide{})});
  }
  for (const SurfaceCurve& c : doc.curves)
    if (c.path.closed && on_mesh(c.path))
      out.push_back({c.info.id, c.path, c.region.value_or(RegionSide{})});
  return out;
}

}  // namespace

int run_region(const std::vector<std::string>& argv) {
  const Arguments args(argv, {"mesh", "id", "out"}, {"inside-only"});
  if (args.positional().size() != 1)
    throw UsageError("region needs one document: region DOC [--mesh M]... [--id N] --out F");
  const std::string in_path = args.positional()[0];
  const std::string out_path = args.required("out");
  try {
    (void)region_format_of(out_path);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  Document doc = load_document(in_path);
  const Scene scene = load_document_scene(doc, args.values("mesh"));
  const std::vector<ClosedCurve> curves = closed_curves(doc, scene);
  const ClosedCurve* chosen = nullptr;
  if (auto id_text = args.value("id")) {
    const double id = parse_number(*id_text, "--id");
    for (const ClosedCurve& c : curves)
      if (c.id == id) chosen = &c;
    if (!chosen)
      throw UsageError("annotation " + *id_text + " is not a closed curve on a mesh of " + in_path);
  } else if (curves.size() == 1) {
    chosen = &curves[0];
  } else {
    throw UsageError(curves.empty() ? in_path + " has no closed curve on a mesh"
                                    : in_path + " has " + std::to_string(curves.size()) +
                                          " closed curves: choose one with --id N");
  }
  Region region;
  try {
    region = cut_region(scene, chosen->path, chosen->side);
  } catch (const RegionError& e) {
    std::fprintf(stderr, "sketch3d-cli region: annotation %d: %s\n", chosen->id, e.what());
    return 1;
  }
  export_region(region.cut, {chosen->id, args.flag("inside-only")}, out_path);
  std::fprintf(stderr, "region: annotation %d: area %.17g, perimeter %.17g (%s); %zu faces to %s\n",
               chosen->id, region.area, region.perimeter, doc.unit.c_str(),
               region.cut.triangles.size(), out_path.c_str());
  return 0;
}

}  // namespace sketch::cli
