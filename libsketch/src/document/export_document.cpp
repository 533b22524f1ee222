// SPDX-License-Identifier: BSD-3-Clause
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "atomic_file.h"
#include "export_support.h"
#include "sketch/document/interop.h"

namespace sketch {

std::vector<StrokePoints> evaluate_document(const Document& document,
                                            const ExportOptions& options) {
  std::vector<StrokePoints> out;
  out.reserve(document.strokes.size());
  for (const DrawnStroke& s : document.strokes)
    out.push_back(evaluate_curve(s.curve, s.projection, s.width, options.points_per_segment));
  return out;
}

std::string number_text(double v) {
  char buf[40];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

ExportFormat parse_export_format(const std::string& name) {
  if (name == "vtp") return ExportFormat::vtp;
  if (name == "obj") return ExportFormat::obj;
  if (name == "csv") return ExportFormat::csv;
  if (name == "mrk.json") return ExportFormat::markups;
  if (name == "pp") return ExportFormat::pp;
  if (name == "wadm.jsonld") return ExportFormat::wadm;
  throw std::invalid_argument(
      "export format must be vtp, obj, csv, mrk.json, pp or wadm.jsonld, not '" + name + "'");
}

ExportFormat export_format_of(const std::string& path) {
  auto ends = [&](const std::string& e) {
    return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".mrk.json")) return ExportFormat::markups;
  if (ends(".vtp")) return ExportFormat::vtp;
  if (ends(".obj")) return ExportFormat::obj;
  if (ends(".csv")) return ExportFormat::csv;
  if (ends(".pp")) return ExportFormat::pp;
  if (ends(".wadm.jsonld")) return ExportFormat::wadm;
  throw std::invalid_argument(path +
                              ": unknown export file type (.vtp, .obj, .csv, .mrk.json, .pp, "
                              ".wadm.jsonld)");
}

void save_text_atomically(const std::string& path, const std::string& text) {
  detail::write_file_atomically(path, text);
}

void export_document(const Document& document, const std::string& path, ExportFormat format,
                     const ExportOptions& options) {
  std::ostringstream text;
  switch (format) {
    case ExportFormat::vtp:
      write_vtp(document, text, options);
      break;
    case ExportFormat::obj:
      write_obj(document, text, options);
      break;
    case ExportFormat::csv:
      write_csv(document, text, options);
      break;
    case ExportFormat::markups:
      write_markups(document, text, options);
      break;
    case ExportFormat::pp:
      write_pickpoints(document, text, options);
      break;
    case ExportFormat::wadm:
      write_web_annotations(document, text, options);
      break;
  }
  detail::write_file_atomically(path, text.str());
}

}  // namespace sketch
