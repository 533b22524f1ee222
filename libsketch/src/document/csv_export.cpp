// SPDX-License-Identifier: BSD-3-Clause
// CSV: one row per evaluated curve point.
#include <string>

#include "export_support.h"

namespace sketch {

std::string csv_quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

void write_csv(const Document& document, std::ostream& out, const ExportOptions& options) {
  const std::vector<StrokePoints> all = evaluate_document(document, options);
  out << "stroke,piece,index,x,y,z,width,pressure,arc_length,surface,triangle,label\n";
  for (std::size_t s = 0; s < all.size(); ++s) {
    const std::string label = csv_quoted(document.strokes[s].info.label);
    for (std::size_t k = 0; k < all[s].size(); ++k)
      for (std::size_t i = 0; i < all[s][k].size(); ++i) {
        const CurvePoint& p = all[s][k][i];
        out << s << "," << k << "," << i << "," << number_text(p.position.x) << ","
            << number_text(p.position.y) << "," << number_text(p.position.z) << ","
            << number_text(p.width) << "," << number_text(p.pressure) << ","
            << number_text(p.arc_length) << "," << p.surface << "," << p.triangle << "," << label
            << "\n";
      }
  }
}

}  // namespace sketch
