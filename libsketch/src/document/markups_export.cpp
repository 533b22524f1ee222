// SPDX-License-Identifier: BSD-3-Clause
// 3D Slicer markups JSON (.mrk.json, schema v1.0.3): one open curve ("Curve") per piece.
#include <nlohmann/json.hpp>

#include <stdexcept>

#include "export_support.h"

namespace sketch {

void write_markups(const Document& document, std::ostream& out, const ExportOptions& options) {
  using Json = nlohmann::json;
  const std::string& system = options.markups_coordinate_system;
  if (system != "LPS" && system != "RAS")
    throw std::invalid_argument("markups coordinate system must be LPS or RAS");
  const std::vector<StrokePoints> all = evaluate_document(document, options);
  Json markups = Json::array();
  for (std::size_t s = 0; s < all.size(); ++s) {
    const DrawnStroke& stroke = document.strokes[s];
    for (std::size_t k = 0; k < all[s].size(); ++k) {
      std::string name = stroke.label.empty() ? "stroke " + std::to_string(s) : stroke.label;
      if (all[s].size() > 1) name += " (" + std::to_string(k + 1) + ")";
      Json points = Json::array();
      for (std::size_t i = 0; i < all[s][k].size(); ++i) {
        const CurvePoint& p = all[s][k][i];
        points.push_back({{"id", std::to_string(i + 1)},
                          {"label", name + "-" + std::to_string(i + 1)},
                          {"description", ""},
                          {"associatedNodeID", ""},
                          {"position", {p.position.x, p.position.y, p.position.z}},
                          {"orientation", {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0}},
                          {"selected", true},
                          {"locked", false},
                          {"visibility", true},
                          {"positionStatus", "defined"}});
      }
      const Json color = {stroke.color.r, stroke.color.g, stroke.color.b};
      markups.push_back({{"type", "Curve"},
                         {"name", name},
                         {"coordinateSystem", system},
                         {"coordinateUnits", "mm"},
                         {"locked", false},
                         {"fixedNumberOfControlPoints", false},
                         {"labelFormat", "%N-%d"},
                         {"controlPoints", std::move(points)},
                         {"measurements", Json::array()},
                         {"display",
                          {{"visibility", true},
                           {"opacity", 1.0},
                           {"color", color},
                           {"selectedColor", color},
                           {"propertiesLabelVisibility", false},
                           {"pointLabelsVisibility", false},
                           {"textScale", 3.0},
                           {"glyphType", "Sphere3D"},
                           {"glyphScale", 1.0},
                           {"glyphSize", 5.0},
                           {"useGlyphScale", true},
                           {"sliceProjection", false},
                           {"lineThickness", 0.2}}}});
    }
  }
  const Json doc = {{"@schema",
                     "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/"
                     "Markups/Resources/Schema/markups-schema-v1.0.3.json#"},
                    {"markups", std::move(markups)}};
  out << doc.dump(2, ' ', false, Json::error_handler_t::replace) << "\n";
}

}  // namespace sketch
