// SPDX-License-Identifier: BSD-3-Clause
// Wavefront OBJ: vertices and polyline (`l`) elements, one object per stroke.
#include <string>

#include "export_support.h"

namespace sketch {
namespace {

std::string object_name(std::size_t index, const std::string& label) {
  std::string name = "stroke_" + std::to_string(index);
  if (label.empty()) return name;
  name += "_";
  for (char c : label)
    name += (c == ' ' || c == '\t' || c == '\n' || c == '\r') ? '_' : c;
  return name;
}

}  // namespace

void write_obj(const Document& document, std::ostream& out, const ExportOptions& options) {
  const std::vector<StrokePoints> all = evaluate_document(document, options);
  out << "# sketch3d curves: one object per stroke, one polyline (l) per piece\n";
  std::size_t next = 1;  // OBJ vertex indices start at 1
  for (std::size_t s = 0; s < all.size(); ++s) {
    out << "o " << object_name(s, document.strokes[s].info.label) << "\n";
    for (const auto& piece : all[s]) {
      for (const CurvePoint& p : piece)
        out << "v " << number_text(p.position.x) << " " << number_text(p.position.y) << " "
            << number_text(p.position.z) << "\n";
      if (piece.size() >= 2) {
        out << "l";
        for (std::size_t i = 0; i < piece.size(); ++i)
          out << " " << next + i;
        out << "\n";
      }
      next += piece.size();
    }
  }
}

}  // namespace sketch
