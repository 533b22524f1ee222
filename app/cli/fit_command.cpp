// SPDX-License-Identifier: GPL-3.0-or-later
// sketch3d-cli fit DOC [--tolerance-px T] --out DOC2 [--reproject]
#include <cstdio>
#include <memory>
#include <optional>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/mesh_setup.h"
#include "sketch/document/document.h"

namespace sketch::cli {

int run_fit(const std::vector<std::string>& argv) {
  const Arguments args(argv, {"tolerance-px", "out"}, {"reproject"});
  if (args.positional().size() != 1) throw UsageError("fit needs one document: fit DOC --out DOC2");
  const std::string in_path = args.positional()[0];
  const std::string out_path = args.required("out");
  std::optional<double> tolerance;
  if (auto t = args.value("tolerance-px")) tolerance = parse_positive("tolerance-px", *t);
  Document doc = load_document(in_path);
  for (const std::string& w : check_mesh_files(doc))
    std::fprintf(stderr, "sketch3d-cli fit: %s: warning: %s\n", in_path.c_str(), w.c_str());
  for (DrawnStroke& s : doc.strokes)
    if (tolerance) s.stroke.settings.tolerance_px = *tolerance;

  if (args.flag("reproject")) {
    // The raw samples again, through each stroke's camera, onto the document's surfaces.
    const Scene scene = load_document_scene(doc, {});
    for (DrawnStroke& s : doc.strokes)
      reproject(s, scene);
  } else {
    for (DrawnStroke& s : doc.strokes)
      refit(s);
  }
  std::size_t segments = 0;
  for (const DrawnStroke& s : doc.strokes)
    segments += s.curve.segments.size();
  save_document(doc, out_path);
  std::fprintf(stderr, "fit: %zu strokes, %zu curve segments\n", doc.strokes.size(), segments);
  return 0;
}

}  // namespace sketch::cli
