// SPDX-License-Identifier: GPL-3.0-or-later
// sketch3d-cli transfer DOC --from-mesh A --to-mesh B [--transform "m00 ... m33"]
//     [--max-distance D] [--max-normal-angle DEG] [--csv POINTS.csv] --out DOC2
// Moves a document's annotations from mesh A (one of its meshes) onto mesh B, another version
// of the scan (docs/annotations.md, "Transferring annotations to another mesh"). Flagged points
// are listed on stderr; the last line on stdout is the summary. DOC itself is never written.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/mesh_setup.h"
#include "sketch/annotations/transfer.h"
#include "sketch/document/exports.h"
#include "sketch/mesh/content_hash.h"

namespace sketch::cli {
namespace {

namespace fs = std::filesystem;

/// 16 numbers (row-major 4x4, spaces or commas between) as an affine transform.
AffineTransform parse_transform(const std::string& text) {
  std::string spaced = text;
  for (char& c : spaced)
    if (c == ',') c = ' ';
  std::istringstream in(spaced);
  std::vector<double> m;
  for (std::string word; in >> word;)
    m.push_back(parse_number(word, "--transform: entry"));
  if (m.size() != 16)
    throw UsageError("--transform needs 16 numbers (a row-major 4x4 matrix), got " +
                     std::to_string(m.size()));
  if (m[12] != 0 || m[13] != 0 || m[14] != 0 || m[15] != 1)
    throw UsageError("--transform: the last row must be 0 0 0 1 (an affine transform)");
  AffineTransform t;
  for (int i = 0; i < 12; ++i)
    t.m[static_cast<std::size_t>(i)] = m[static_cast<std::size_t>(i)];
  try {
    t.inverse();
  } catch (const std::invalid_argument&) {
    throw UsageError("--transform is singular (it cannot be inverted)");
  }
  return t;
}

void require_file(const std::string& path, const std::string& option) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw UsageError(option + " " + path + ": no such file");
}

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::equivalent(a, b, ec)) return true;
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

std::string csv_text(const std::string& s) {
  std::string out = "\"";
  for (char c : s)
    out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string points_csv(const TransferReport& report) {
  std::ostringstream out;
  out.precision(9);
  out << "id,kind,label,index,outcome,residual,normal_angle,x,y,z\n";
  for (const TransferredPoint& p : report.points) {
    out << p.annotation << ',' << p.kind << ',' << csv_text(p.label) << ',' << p.index << ','
        << (p.flagged() ? "flagged" : "moved") << ',';
    if (p.residual) out << *p.residual;
    out << ',' << p.normal_angle_deg << ',' << p.to.x << ',' << p.to.y << ',' << p.to.z << "\n";
  }
  return out.str();
}

}  // namespace

int run_transfer(const std::vector<std::string>& argv) {
  const Arguments args(
      argv, {"from-mesh", "to-mesh", "transform", "max-distance", "max-normal-angle", "csv", "out"},
      {});
  if (args.positional().size() != 1)
    throw UsageError(
        "transfer needs one document: transfer DOC --from-mesh A --to-mesh B --out DOC2");
  const std::string in_path = args.positional()[0];
  const std::string from = args.required("from-mesh");
  const std::string to = args.required("to-mesh");
  const std::string out_path = args.required("out");
  require_file(in_path, "document");
  require_file(from, "--from-mesh");
  require_file(to, "--to-mesh");
  if (same_file(in_path, out_path))
    throw UsageError("--out " + out_path + " is the input document: it is never overwritten");
  TransferOptions options;
  if (auto t = args.value("transform")) options.transform = parse_transform(*t);
  if (auto d = args.value("max-distance"))
    options.max_distance = parse_positive("max-distance", *d);
  if (auto a = args.value("max-normal-angle")) {
    options.max_normal_angle_deg = parse_number(*a, "--max-normal-angle");
    if (options.max_normal_angle_deg < 0 || options.max_normal_angle_deg > 180)
      throw UsageError("--max-normal-angle must be between 0 and 180 degrees, not " + *a);
  }
  options.mesh_path = to;

  Document doc = load_document(in_path);
  int surface = -1;
  for (std::size_t i = 0; i < doc.meshes.size() && surface < 0; ++i)
    if (same_file(doc.meshes[i].path, from)) surface = static_cast<int>(i);
  if (surface < 0) {
    std::string used;
    for (const DocumentMesh& m : doc.meshes)
      used += (used.empty() ? "" : ", ") + m.path.string();
    throw UsageError(in_path + " does not use mesh " + from +
                     (used.empty() ? " (it has no meshes)" : " (its meshes: " + used + ")"));
  }
  const DocumentMesh& old = doc.meshes[static_cast<std::size_t>(surface)];
  if (!old.hash.empty() && old.hash != file_content_hash(from))
    std::fprintf(stderr,
                 "sketch3d-cli transfer: %s: warning: not the mesh the document recorded (its "
                 "content changed): old bindings may not hold\n",
                 from.c_str());

  // The old scene is the document's (its meshes from their paths); the new mesh is placed with
  // the document's transform of the old one.
  const Scene source = load_document_scene(doc, {});
  Scene target;
  target.add_mesh(std::make_shared<const TriangleMesh>(load_mesh_reporting(to).mesh),
                  old.transform);

  const TransferReport report = transfer_document(doc, surface, &source, target, 0, options);
  save_document(doc, out_path);
  if (auto csv = args.value("csv")) save_text_atomically(*csv, points_csv(report));

  for (const TransferredPoint& p : report.points) {
    if (!p.flagged()) continue;
    std::string residual = "nothing in reach";
    if (p.residual) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "residual %.6g, normal %.3g degrees", *p.residual,
                    p.normal_angle_deg);
      residual = buf;
    }
    std::fprintf(stderr,
                 "sketch3d-cli transfer: flagged: annotation %d '%s' (%s) point %zu: %s (%s); "
                 "left in place, unbound\n",
                 p.annotation, p.label.c_str(), p.kind.c_str(), p.index,
                 transfer_outcome_text(p.outcome), residual.c_str());
  }
  if (report.straight_joins > 0)
    std::fprintf(stderr, "sketch3d-cli transfer: %zu curve joins could not be walked on %s\n",
                 report.straight_joins, to.c_str());
  if (report.rebuilt_paths + report.dropped_paths > 0)
    std::fprintf(stderr,
                 "sketch3d-cli transfer: stroke paths: %zu rebuilt from their samples, %zu left "
                 "empty\n",
                 report.rebuilt_paths, report.dropped_paths);
  std::fprintf(stderr, "transfer: maximum distance %.6g; wrote %s\n", report.max_distance,
               out_path.c_str());
  std::cout << report.summary_line() << "\n";
  return 0;
}

}  // namespace sketch::cli
