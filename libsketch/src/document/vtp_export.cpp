// SPDX-License-Identifier: BSD-3-Clause
// VTK XML PolyData, written as plain ASCII text (no VTK needed).
#include <cstdint>
#include <string>

#include "export_support.h"

namespace sketch {
namespace {

std::string escape_xml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

template <typename Fn>
void data_array(std::ostream& out, const char* type, const std::string& name, int components,
                const std::vector<StrokePoints>& all, Fn&& value) {
  out << "        <DataArray type=\"" << type << "\" Name=\"" << escape_xml(name) << "\"";
  if (components > 1) out << " NumberOfComponents=\"" << components << "\"";
  out << " format=\"ascii\">\n";
  for (std::size_t s = 0; s < all.size(); ++s)
    for (const auto& piece : all[s])
      for (const CurvePoint& p : piece) {
        out << "          ";
        value(out, s, p);
        out << "\n";
      }
  out << "        </DataArray>\n";
}

}  // namespace

void write_vtp(const Document& document, std::ostream& out, const ExportOptions& options) {
  const std::vector<StrokePoints> all = evaluate_document(document, options);
  std::size_t points = 0, lines = 0;
  for (const auto& stroke : all)
    for (const auto& piece : stroke) {
      points += piece.size();
      ++lines;
    }
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n"
         "  <PolyData>\n";
  // Field data: one label and one length per stroke. ASCII string arrays are the bytes of each
  // string as integers, each string ended by a 0.
  out << "    <FieldData>\n"
      << "      <Array type=\"String\" Name=\"label\" NumberOfTuples=\"" << document.strokes.size()
      << "\" format=\"ascii\">\n";
  for (const DrawnStroke& s : document.strokes) {
    out << "        ";
    for (unsigned char c : s.info.label)
      out << static_cast<int>(c) << " ";
    out << "0\n";
  }
  out << "      </Array>\n"
      << "      <DataArray type=\"Float64\" Name=\"length\" NumberOfTuples=\""
      << document.strokes.size() << "\" format=\"ascii\">\n";
  for (const DrawnStroke& s : document.strokes)
    out << "        " << number_text(s.length()) << "\n";
  out << "      </DataArray>\n    </FieldData>\n";

  out << "    <Piece NumberOfPoints=\"" << points << "\" NumberOfVerts=\"0\" NumberOfLines=\""
      << lines << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  out << "      <PointData Scalars=\"width\">\n";
  data_array(out, "Float64", "width", 1, all,
             [](std::ostream& o, std::size_t, const CurvePoint& p) { o << number_text(p.width); });
  data_array(
      out, "Float64", "pressure", 1, all,
      [](std::ostream& o, std::size_t, const CurvePoint& p) { o << number_text(p.pressure); });
  data_array(
      out, "Float64", "arc_length", 1, all,
      [](std::ostream& o, std::size_t, const CurvePoint& p) { o << number_text(p.arc_length); });
  data_array(out, "Int32", "surface", 1, all,
             [](std::ostream& o, std::size_t, const CurvePoint& p) { o << p.surface; });
  data_array(out, "Int64", "triangle_id", 1, all,
             [](std::ostream& o, std::size_t, const CurvePoint& p) { o << p.triangle; });
  data_array(out, "Int32", "stroke", 1, all,
             [](std::ostream& o, std::size_t s, const CurvePoint&) { o << s; });
  out << "      </PointData>\n";

  out << "      <CellData>\n        <DataArray type=\"Int32\" Name=\"stroke\" format=\"ascii\">\n";
  for (std::size_t s = 0; s < all.size(); ++s)
    for (std::size_t k = 0; k < all[s].size(); ++k)
      out << "          " << s << "\n";
  out << "        </DataArray>\n      </CellData>\n";

  out << "      <Points>\n";
  data_array(out, "Float64", "Points", 3, all,
             [](std::ostream& o, std::size_t, const CurvePoint& p) {
               o << number_text(p.position.x) << " " << number_text(p.position.y) << " "
                 << number_text(p.position.z);
             });
  out << "      </Points>\n";

  out << "      <Lines>\n        <DataArray type=\"Int64\" Name=\"connectivity\" "
         "format=\"ascii\">\n";
  std::int64_t index = 0;
  for (const auto& stroke : all)
    for (const auto& piece : stroke) {
      out << "         ";
      for (std::size_t i = 0; i < piece.size(); ++i)
        out << " " << index++;
      out << "\n";
    }
  out << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" "
         "format=\"ascii\">\n";
  std::int64_t offset = 0;
  for (const auto& stroke : all)
    for (const auto& piece : stroke) {
      offset += static_cast<std::int64_t>(piece.size());
      out << "          " << offset << "\n";
    }
  out << "        </DataArray>\n      </Lines>\n"
         "    </Piece>\n  </PolyData>\n</VTKFile>\n";
}

}  // namespace sketch
