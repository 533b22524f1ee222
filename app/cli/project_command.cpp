// SPDX-License-Identifier: GPL-3.0-or-later
// sketch3d-cli project --mesh M... [--plane "px py pz nx ny nz"]... --camera C --stroke S
//                      --out O [--placement P] [--on-miss split|plane] [--tolerance-px T]
//                      [--close-px N] [--label L] [--bench N]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/mesh_setup.h"
#include "sketch/camera/camera_json.h"
#include "sketch/document/document.h"
#include "sketch/document/exports.h"
#include "sketch/mesh/content_hash.h"
#include "sketch/strokes/active_plane.h"
#include "sketch/strokes/stroke_csv.h"

namespace sketch::cli {
namespace {

/// The stroke file (display coordinates; see sketch/strokes/stroke_csv.h), which must hold samples.
std::vector<PenSample> read_stroke(const std::string& path) {
  std::vector<PenSample> samples;
  try {
    samples = read_stroke_csv_file(path);
  } catch (const StrokeFileError& e) {
    throw UsageError(e.what());
  }
  if (samples.empty()) throw UsageError(path + ": the stroke has no samples");
  return samples;
}

DrawingPlane parse_plane(const std::string& text) {
  std::istringstream s(text);
  double v[6];
  for (double& x : v)
    if (!(s >> x) || !std::isfinite(x))
      throw UsageError("--plane needs six numbers 'px py pz nx ny nz', got '" + text + "'");
  std::string rest;
  if (s >> rest) throw UsageError("--plane needs six numbers, got '" + text + "'");
  DrawingPlane p;
  p.point = {v[0], v[1], v[2]};
  p.normal = {v[3], v[4], v[5]};
  if (dot(p.normal, p.normal) == 0) throw UsageError("--plane: the normal is zero");
  return p;
}

void write_hits_csv(const std::string& path, const ProjectedStroke& p) {
  std::ofstream out(path);
  if (!out) throw UsageError(path + ": cannot write the file");
  out << "index,hit,x,y,z,surface,triangle,b1,b2\n";
  char line[256];
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    const auto& h = p.points[i];
    if (!h) {
      std::snprintf(line, sizeof line, "%zu,0,,,,,,,\n", i);
    } else if (h->triangle >= 0) {
      std::snprintf(line, sizeof line, "%zu,1,%.17g,%.17g,%.17g,%d,%lld,%.9g,%.9g\n", i, h->point.x,
                    h->point.y, h->point.z, h->surface, static_cast<long long>(h->triangle), h->b1,
                    h->b2);
    } else {
      std::snprintf(line, sizeof line, "%zu,1,%.17g,%.17g,%.17g,%d,-1,,\n", i, h->point.x,
                    h->point.y, h->point.z, h->surface);
    }
    out << line;
  }
  out.flush();
  if (!out) throw UsageError(path + ": writing failed");
}

/// --bench N: a whole number of runs from 1 to 1000000 (a fraction, 0 or a count beyond an int
/// once ran zero times and read the median of nothing).
int parse_runs(const std::string& text) {
  constexpr long long kMaxRuns = 1'000'000;
  std::size_t used = 0;
  long long runs = 0;
  try {
    runs = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || runs < 1 || runs > kMaxRuns)
    throw UsageError("--bench must be a whole number of runs from 1 to " +
                     std::to_string(kMaxRuns) + ", not '" + text + "'");
  return static_cast<int>(runs);
}

}  // namespace

int run_project(const std::vector<std::string>& argv) {
  const Arguments args(argv,
                       {"mesh", "plane", "camera", "stroke", "out", "placement", "on-miss",
                        "tolerance-px", "close-px", "label", "bench"},
                       {});
  const std::string out_path = args.required("out");
  if (!ends_with(out_path, ".csv") && !ends_with(out_path, ".sketch.json") &&
      !ends_with(out_path, ".vtp"))
    throw UsageError("--out must end in .csv, .sketch.json or .vtp: " + out_path);
  Stroke stroke;
  try {
    stroke.camera = read_camera_file(args.required("camera"));
    if (auto p = args.value("placement")) stroke.settings.placement = parse_placement(*p);
    if (auto m = args.value("on-miss")) stroke.settings.on_miss = parse_on_miss(*m);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (auto t = args.value("tolerance-px"))
    stroke.settings.tolerance_px = parse_positive("tolerance-px", *t);
  if (auto c = args.value("close-px")) {
    stroke.settings.close_px = parse_number(*c, "--close-px");
    if (stroke.settings.close_px < 0) throw UsageError("--close-px must not be negative");
  }
  const auto bench = args.value("bench");
  const int runs = bench ? parse_runs(*bench) : 0;
  stroke.samples = read_stroke(args.required("stroke"));
  const auto mesh_paths = args.values("mesh");
  const auto plane_texts = args.values("plane");
  if (mesh_paths.empty() && plane_texts.empty())
    throw UsageError("give at least one --mesh or --plane");

  // Surfaces: meshes, then planes, in command-line order.
  Document doc;
  Scene scene;
  for (const std::string& path : mesh_paths) {
    auto mesh = std::make_shared<const TriangleMesh>(load_mesh_reporting(path).mesh);
    scene.add_mesh(mesh);
    doc.meshes.push_back({path, AffineTransform::identity(), file_content_hash(path), nullptr});
  }
  for (const std::string& text : plane_texts) {
    const DrawingPlane plane = parse_plane(text);
    scene.add_plane(plane);
    doc.planes.push_back({plane, nullptr});
  }
  // The active plane is the first --plane, as a new document's first plane is in the app.
  stroke.settings = on_active_plane(stroke.settings, scene, 0);

  DrawnStroke drawn = draw_stroke(scene, stroke);
  drawn.info.label = args.value("label").value_or("");
  if (runs > 0) {
    // Projection + fitting of the whole stroke, repeated: the median on stderr.
    std::vector<double> ms;
    for (int i = 0; i < runs; ++i) {
      const auto start = std::chrono::steady_clock::now();
      DrawnStroke again = draw_stroke(scene, stroke);
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count());
      // The same input must give the same curve; say so rather than exit without a word.
      if (again.curve.segments.size() != drawn.curve.segments.size())
        throw std::runtime_error("--bench: run " + std::to_string(i + 1) + " gave " +
                                 std::to_string(again.curve.segments.size()) +
                                 " curve segments, the first projection " +
                                 std::to_string(drawn.curve.segments.size()));
    }
    std::sort(ms.begin(), ms.end());
    std::fprintf(stderr, "project: bench %d runs, %zu samples: median %.3f ms (min %.3f)\n", runs,
                 stroke.samples.size(), ms[ms.size() / 2], ms.front());
  }
  std::fprintf(stderr,
               "project: %zu samples, %zu hits, %zu pieces, %zu curve segments, "
               "length %.6g%s\n",
               drawn.stroke.samples.size(), drawn.projection.hit_count(),
               drawn.projection.pieces.size(), drawn.curve.segments.size(), drawn.length(),
               drawn.closed ? ", closed" : "");

  if (ends_with(out_path, ".csv")) {
    write_hits_csv(out_path, drawn.projection);
    return 0;
  }
  doc.strokes.push_back(std::move(drawn));
  if (ends_with(out_path, ".vtp"))
    export_document(doc, out_path, ExportFormat::vtp);
  else
    save_document(doc, out_path);
  return 0;
}

}  // namespace sketch::cli
