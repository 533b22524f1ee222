// SPDX-License-Identifier: GPL-3.0-or-later
// sketch3d-cli region DOC [--mesh M]... [--id N] [--inside-only] --out F.vtp|F.ply|F.obj:
// the mesh cut along one closed curve (--id) or along all of them, with per-face `region` (the
// annotation's id, 0 outside) and `source_triangle`.
#include <cstdio>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/mesh_setup.h"
#include "sketch/annotations/region_export.h"
#include "sketch/annotations/region_set.h"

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
  const bool inside_only = args.flag("inside-only");
  if (auto id_text = args.value("id")) {
    const double id = parse_number(*id_text, "--id");
    const ClosedCurve* chosen = nullptr;
    for (const ClosedCurve& c : curves)
      if (c.id == id) chosen = &c;
    if (!chosen)
      throw UsageError("annotation " + *id_text + " is not a closed curve on a mesh of " + in_path);
    Region region;
    try {
      region = cut_region(scene, chosen->path, chosen->side);
    } catch (const RegionError& e) {
      std::fprintf(stderr, "sketch3d-cli region: annotation %d: %s\n", chosen->id, e.what());
      return 1;
    }
    export_region(region.cut, {chosen->id, inside_only, {}}, out_path);
    std::fprintf(stderr,
                 "region: annotation %d: area %.17g, perimeter %.17g (%s); %zu faces to %s\n",
                 chosen->id, region.area, region.perimeter, doc.unit.c_str(),
                 region.cut.triangles.size(), out_path.c_str());
    return 0;
  }
  // Every closed curve's region in one cut mesh; a curve that bounds none is left out, said.
  if (curves.empty()) throw UsageError(in_path + " has no closed curve on a mesh");
  std::vector<Region> regions;
  std::vector<int> ids;
  regions.reserve(curves.size());
  for (const ClosedCurve& c : curves) {
    try {
      regions.push_back(cut_region(scene, c.path, c.side));
      ids.push_back(c.id);
    } catch (const RegionError& e) {
      std::fprintf(stderr, "sketch3d-cli region: annotation %d left out: %s\n", c.id, e.what());
    }
  }
  if (regions.empty()) {
    std::fprintf(stderr, "sketch3d-cli region: no closed curve of %s bounds a region\n",
                 in_path.c_str());
    return 1;
  }
  std::vector<LabelledRegion> labelled;
  for (std::size_t i = 0; i < regions.size(); ++i)
    labelled.push_back({ids[i], &regions[i]});
  RegionSetCut set;
  try {
    set = combine_regions(scene, labelled);
  } catch (const RegionError& e) {
    std::fprintf(stderr, "sketch3d-cli region: %s\n", e.what());
    return 1;
  }
  export_region(set.cut, {0, inside_only, set.region}, out_path);
  for (std::size_t i = 0; i < regions.size(); ++i)
    std::fprintf(stderr, "region: annotation %d: area %.17g, perimeter %.17g (%s)\n", ids[i],
                 regions[i].area, regions[i].perimeter, doc.unit.c_str());
  std::fprintf(stderr, "region: %zu regions, %zu faces to %s\n", regions.size(),
               set.cut.triangles.size(), out_path.c_str());
  return 0;
}

}  // namespace sketch::cli
