// SPDX-License-Identifier: BSD-3-Clause
// Reading 3D Slicer markups files (.mrk.json, schema v1.0.x) into FileAnnotations: Fiducial,
// Line, Angle, Curve and ClosedCurve markups, in LPS or RAS, in mm or um; our own "sketch3d"
// extension (markups_export.cpp) read back when present. import_stage.cpp binds and appends.
#include <limits>
#include <string>

#include "document_parts.h"
#include "import_stage.h"
#include "interop_support.h"
#include "json_reading.h"

namespace sketch {
namespace {

using namespace json_reading;
using interop::FileAnnotation;
using interop::FileContents;
using interop::FilePoint;

constexpr std::size_t kMaxText = 1 << 16;

struct SlicerType {
  const char* name;
  bool curve;
  MarkupKind kind;
  bool closed;
  std::size_t max_points;  ///< 0: any
};

constexpr SlicerType kTypes[] = {
    {"Fiducial", false, MarkupKind::landmarks, false, 0},
    {"Line", false, MarkupKind::line, false, 2},
    {"Angle", false, MarkupKind::angle, false, 3},
    {"Curve", true, MarkupKind::landmarks, false, 0},
    {"ClosedCurve", true, MarkupKind::landmarks, true, 0},
};

std::string text(const Json& j, const char* key, const std::string& place) {
  const Json* v = optional_member(j, key);
  return v ? string(*v, dot(place, key), kMaxText) : std::string();
}

/// "mm" from "mm" or from a coded entry ["mm", "UCUM", "millimeter"].
std::string units_of(const Json& j, const std::string& place) {
  if (j.is_string()) return string(j, place, 64);
  if (!j.is_array()) fail(place, "expected a unit or a coded unit [code, \"UCUM\", meaning]");
  array(j, place, 3, 3);
  std::string code = string(j[0], at(place, 0), 64);
  if (string(j[1], at(place, 1), 64) != "UCUM")
    fail(at(place, 1), "only UCUM coded units are supported");
  string(j[2], at(place, 2), kMaxText);
  return code;
}

Vec3d position_of(const Json& j, const std::string& place) {
  if (!j.is_array() || j.size() != 3) fail(place, "expected 3 numbers");
  for (std::size_t i = 0; i < 3; ++i)
    if (!j[i].is_number()) fail(place, "expected 3 numbers");
  return {number(j[0], at(place, 0)), number(j[1], at(place, 1)), number(j[2], at(place, 2))};
}

SurfaceHit binding_of(const Json& attachment, const Json* normal, const std::string& place,
                      const std::string& normal_place) {
  const Json& a = array(attachment, place, 4, 4);
  SurfaceHit h;
  h.surface =
      static_cast<int>(integer(a[0], at(place, 0), kViewPlane, std::numeric_limits<int>::max()));
  h.triangle = integer(a[1], at(place, 1), -1, std::numeric_limits<std::uint32_t>::max());
  h.b1 = number(a[2], at(place, 2));
  h.b2 = number(a[3], at(place, 3));
  if (normal && !normal->is_null()) h.normal = vec3(*normal, normal_place);
  return h;
}

/// Our extension on one markup: identity, meaning and bindings.
void read_extension(const Json& ext, const std::string& place, const SlicerType& type,
                    std::size_t point_count, FileAnnotation& a) {
  object(ext, place);
  a.own = true;
  a.info.id = static_cast<int>(
      integer(member(ext, "id", place), dot(place, "id"), 1, std::numeric_limits<int>::max() - 1));
  if (const Json* k = optional_member(ext, "kind")) {
    const std::string kind = string(*k, dot(place, "kind"), 64);
    const std::string expected = type.curve ? "curve" : markup_kind_name(type.kind);
    if (kind != expected)
      fail(dot(place, "kind"), "\"" + kind + "\" does not match the markup's type " + type.name);
  }
  a.info.label = text(ext, "label", place);
  a.info.category = text(ext, "category", place);
  a.info.description = text(ext, "description", place);
  if (const Json* t = optional_member(ext, "tags")) {
    const std::string tp = dot(place, "tags");
    array(*t, tp, kMaxDocumentItems);
    for (std::size_t i = 0; i < t->size(); ++i)
      a.info.tags.push_back(string((*t)[i], at(tp, i), kMaxText));
  }
  if (type.curve && optional_member(ext, "origin")) a.origin = text(ext, "origin", place);
  if (const Json* h = optional_member(ext, "mesh_hashes")) {
    const std::string hp = dot(place, "mesh_hashes");
    object(*h, hp);
    for (auto it = h->begin(); it != h->end(); ++it) {
      const std::string& key = it.key();
      if (key.empty() || key.size() > 9 || key.find_first_not_of("0123456789") != std::string::npos)
        fail(hp, "\"" + key + "\" is not a surface number");
      a.mesh_hashes[std::stoi(key)] = string(it.value(), dot(hp, key.c_str()), kMaxText);
    }
  }
  const Json* attachments = optional_member(ext, "attachments");
  const Json* normals = optional_member(ext, "normals");
  const std::string ap = dot(place, "attachments"), np = dot(place, "normals");
  if (attachments) array(*attachments, ap, kMaxDocumentItems, 0);
  if (normals) array(*normals, np, kMaxDocumentItems, 0);
  if ((attachments && attachments->size() != point_count) ||
      (normals && normals->size() != point_count))
    fail(place, "attachments and normals need one entry per control point");
  if (attachments)
    for (std::size_t i = 0; i < point_count; ++i) {
      FilePoint& p = a.points[i];
      const Json& at_i = (*attachments)[i];
      if (!p.position || at_i.is_null()) continue;
      p.binding = binding_of(at_i, normals ? &(*normals)[i] : nullptr, at(ap, i), at(np, i));
      p.binding->point = *p.position;
    }
  if (const Json* s = optional_member(ext, "skipped")) {
    const std::string sp = dot(place, "skipped");
    array(*s, sp, kMaxDocumentItems);
    for (std::size_t i = 0; i < s->size(); ++i) {
      const auto k = static_cast<std::size_t>(
          integer((*s)[i], at(sp, i), 0, static_cast<long long>(point_count) - 1));
      if (a.points[k].position) fail(at(sp, i), "a skipped point has no position");
      a.points[k].skipped = true;
    }
  }
  if (const Json* r = optional_member(ext, "region")) {
    const std::string rp = dot(place, "region");
    object(*r, rp);
    a.region = RegionSide{};
    if (const Json* seed = optional_member(*r, "seed")) {
      const std::string sp = dot(rp, "seed_attachment");
      SurfaceHit h = binding_of(member(*r, "seed_attachment", rp),
                                optional_member(*r, "seed_normal"), sp, dot(rp, "seed_normal"));
      h.point = position_of(*seed, dot(rp, "seed"));
      a.region->seed = h;
    }
  }
}

struct Reader {
  const Document& document;
  const ImportOptions& options;
  FileContents& out;
  std::string root_unit;  ///< from the root extension, "" when none

  /// The factor from the file's unit to the document's (1 when either is unknown).
  double scale(const std::string& file_unit, const std::string& place) {
    if (file_unit == document.unit) return 1;
    const auto from = interop::unit_in_mm(file_unit), to = interop::unit_in_mm(document.unit);
    if (from && to) {
      out.notes.push_back(place + ": coordinates in " + file_unit + " converted to " +
                          document.unit);
      return *from / *to;
    }
    out.notes.push_back(place + ": the file's unit \"" + file_unit +
                        "\" differs from the document's \"" + document.unit +
                        "\"; coordinates taken as they are");
    return 1;
  }

  void markup(const Json& m, const std::string& place) {
    object(m, place);
    const std::string type_name = string(member(m, "type", place), dot(place, "type"), 64);
    const std::string name = text(m, "name", place);
    if (type_name == "Plane" || type_name == "ROI") {
      out.notes.push_back(place + " (\"" + name + "\"): " + type_name +
                          " markups are not imported");
      return;
    }
    const SlicerType* type = nullptr;
    for (const SlicerType& t : kTypes)
      if (type_name == t.name) type = &t;
    if (!type)
      fail(dot(place, "type"), "unknown markup type \"" + type_name +
                                   "\" (known: Fiducial, Line, Angle, Curve, ClosedCurve, "
                                   "Plane, ROI)");
    std::string system = "LPS";  // Slicer's default
    if (const Json* c = optional_member(m, "coordinateSystem")) {
      system = string(*c, dot(place, "coordinateSystem"), 64);
      if (system != "LPS" && system != "RAS")
        fail(dot(place, "coordinateSystem"), "expected \"LPS\" or \"RAS\", got \"" + system + "\"");
    }
    std::string unit = "mm";
    if (const Json* u = optional_member(m, "coordinateUnits"))
      unit = units_of(*u, dot(place, "coordinateUnits"));
    const Json* ext = optional_member(m, interop::kExtension);
    if (ext && optional_member(*ext, "unit"))
      unit = text(*ext, "unit", dot(place, interop::kExtension));
    else if (ext && !root_unit.empty())
      unit = root_unit;
    const double factor = scale(unit, place);

    FileAnnotation a;
    a.curve = type->curve;
    a.kind = type->kind;
    a.closed = type->closed;
    a.info.label = name;
    if (const Json* d = optional_member(m, "display"); d && optional_member(*d, "color"))
      a.color = document_parts::color_from((*d)["color"], dot(dot(place, "display"), "color"));

    const std::string cpp = dot(place, "controlPoints");
    const Json* cps = optional_member(m, "controlPoints");
    if (cps) array(*cps, cpp, kMaxDocumentItems);
    const std::size_t n = cps ? cps->size() : 0;
    if (type->max_points && n > type->max_points)
      fail(cpp, std::string("a ") + type->name + " has at most " +
                    std::to_string(type->max_points) + " control points, got " + std::to_string(n));
    for (std::size_t j = 0; j < n; ++j) {
      const std::string p = at(cpp, j);
      const Json& cp = object((*cps)[j], p);
      FilePoint fp;
      fp.index = j;
      fp.name = text(cp, "label", p);
      std::string status = "defined";
      if (const Json* s = optional_member(cp, "positionStatus")) {
        status = string(*s, dot(p, "positionStatus"), 64);
        if (status != "defined" && status != "preview" && status != "undefined")
          fail(dot(p, "positionStatus"),
               "expected \"undefined\", \"preview\" or \"defined\", got \"" + status + "\"");
      }
      const Json* position = optional_member(cp, "position");
      // Slicer writes "position": "" for an undefined point.
      const bool empty =
          !position || (position->is_string() && position->get_ref<const std::string&>().empty());
      if (status != "undefined" && !empty) {
        const Vec3d file = position_of(*position, dot(p, "position"));
        fp.position =
            interop::convert_system(file, system, options.world_coordinate_system) * factor;
      } else if (status != "undefined") {
        out.notes.push_back(p + ": no position; taken as undefined");
      }
      a.points.push_back(std::move(fp));
    }
    if (ext) read_extension(*ext, dot(place, interop::kExtension), *type, n, a);
    if (a.curve) {
      std::vector<FilePoint> defined;
      for (FilePoint& p : a.points)
        if (p.position) defined.push_back(std::move(p));
      if (defined.size() < a.points.size())
        out.notes.push_back(place + ": " + std::to_string(a.points.size() - defined.size()) +
                            " undefined curve points left out");
      a.points = std::move(defined);
    } else if (type->max_points && a.points.size() < type->max_points) {
      out.notes.push_back(place + ": a " + type->name + " with " + std::to_string(n) +
                          " control points; the missing ones are undefined");
      while (a.points.size() < type->max_points) {
        FilePoint missing;
        missing.index = a.points.size();
        a.points.push_back(missing);
      }
    }
    out.annotations.push_back(std::move(a));
  }

  void root_extension(const Json& ext, const std::string& place) {
    object(ext, place);
    if (const Json* u = optional_member(ext, "unit"))
      root_unit = string(*u, dot(place, "unit"), 64);
    const Json* cats = optional_member(ext, "categories");
    if (!cats) return;
    const std::string cp = dot(place, "categories");
    array(*cats, cp, kMaxDocumentItems);
    for (std::size_t i = 0; i < cats->size(); ++i) {
      const std::string p = at(cp, i);
      out.categories.push_back(document_parts::category_from((*cats)[i], p));
    }
  }
};

}  // namespace

ImportReport import_markups_text(Document& document, const Scene& scene, const std::string& text,
                                 const std::string& name, const ImportOptions& options) {
  if (options.world_coordinate_system != "LPS" && options.world_coordinate_system != "RAS")
    throw std::invalid_argument("the world coordinate system must be LPS or RAS");
  FileContents contents;
  try {
    const Json root = parse_limited(text);
    object(root, "");
    if (const Json* s = optional_member(root, "@schema")) string(*s, "@schema", kMaxText);
    Reader reader{document, options, contents, ""};
    if (const Json* ext = optional_member(root, interop::kExtension))
      reader.root_extension(*ext, interop::kExtension);
    const Json& markups = array(member(root, "markups", ""), "markups", kMaxDocumentItems);
    for (std::size_t i = 0; i < markups.size(); ++i)
      reader.markup(markups[i], at("markups", i));
  } catch (const ShapeError& e) {
    throw parse_error(name, e);
  }
  return interop::apply_import(document, scene, options, name, std::move(contents));
}

ImportReport import_markups(Document& document, const Scene& scene, const std::string& path,
                            const ImportOptions& options) {
  return import_markups_text(document, scene, interop::read_import_file(path), path, options);
}

ImportReport import_annotations(Document& document, const Scene& scene, const std::string& path,
                                const ImportOptions& options) {
  const bool pp = path.size() >= 3 && path.compare(path.size() - 3, 3, ".pp") == 0;
  return pp ? import_pickpoints(document, scene, path, options)
            : import_markups(document, scene, path, options);
}

}  // namespace sketch
