// SPDX-License-Identifier: GPL-3.0-or-later
// sketch3d-cli edit DOC [--mesh M]... --curve ID --move-point K --to "x y z" --out DOC2
// Moves knot K (0-based, in curve order) of the drawn curve with that id to the point of its
// surface nearest "x y z" (docs/editing.md); its surface path is made again from the edited
// curve. DOC itself is never written.
#include <cmath>
#include <cstdio>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/mesh_setup.h"
#include "sketch/editing/knot_editing.h"

namespace sketch::cli {
namespace {

/// The point of surface `on`'s kind nearest `p`: on a mesh by snap-to-surface, on a plane its
/// foot, in space the point itself.
SurfaceHit nearest_on(const Scene& scene, const SurfaceHit& on, const Vec3d& p) {
  if (on.surface >= 0 && on.surface < scene.surface_count() &&
      scene.kind(on.surface) == SurfaceKind::mesh) {
    SnapOptions options;
    options.filter.only = {on.surface};
    const auto s = scene.snap(p, options);
    if (!s) throw UsageError("--to: no point of mesh " + std::to_string(on.surface) + " found");
    return s->hit;
  }
  SurfaceHit h = on;
  h.point = p;
  if (on.surface >= 0 && on.surface < scene.surface_count()) {
    const DrawingPlane& plane = scene.plane(on.surface);
    const Vec3d n = normalize(plane.normal);
    h.point = p - n * dot(p - plane.point, n);
  }
  return h;
}

}  // namespace

int run_edit(const std::vector<std::string>& argv) {
  const Arguments args(argv, {"mesh", "curve", "move-point", "to", "out"}, {});
  if (args.positional().size() != 1)
    throw UsageError(
        "edit needs one document: edit DOC --curve ID --move-point K --to \"x y z\" --out DOC2");
  const std::string in_path = args.positional()[0];
  const std::string out_path = args.required("out");
  const double id = parse_number(args.required("curve"), "--curve");
  const double k = parse_number(args.required("move-point"), "--move-point");
  if (!(k >= 0) || k != std::floor(k))
    throw UsageError("--move-point must be a knot number 0, 1, 2, ...");
  const Vec3d to = parse_point("--to", args.required("to"));
  Document doc = load_document(in_path);
  const Scene scene = load_document_scene(doc, args.values("mesh"));
  DrawnStroke* stroke = nullptr;
  for (DrawnStroke& s : doc.strokes)
    if (s.info.id == id) stroke = &s;
  if (!stroke)
    throw UsageError("annotation " + args.required("curve") + " is not a drawn curve of " +
                     in_path);
  const std::vector<Knot> all = knots(*stroke);
  const auto index = static_cast<std::size_t>(k);
  if (index >= all.size())
    throw UsageError("--move-point " + args.required("move-point") + ": annotation " +
                     args.required("curve") + " has " + std::to_string(all.size()) +
                     " knots (0 to " + std::to_string(all.size() - 1) + ")");
  const SurfacePath& piece = stroke->paths.at(all[index].piece);
  if (piece.points.empty()) throw UsageError("that knot's piece has no surface path to edit");
  const SurfaceHit target = nearest_on(scene, piece.points.front(), to);
  try {
    move_knot(*stroke, scene, index, target);
  } catch (const EditError& e) {
    std::fprintf(stderr, "sketch3d-cli edit: %s\n", e.what());
    return 1;
  }
  save_document(doc, out_path);
  std::printf("moved knot %zu of annotation %d to %.17g %.17g %.17g (%.3g from --to)\n", index,
              stroke->info.id, target.point.x, target.point.y, target.point.z,
              length(target.point - to));
  return 0;
}

}  // namespace sketch::cli
