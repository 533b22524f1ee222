// SPDX-License-Identifier: GPL-3.0-or-later
#include "session.h"

#include <algorithm>

#include "sketch/strokes/active_plane.h"
#include "sketch/strokes/curve_picking.h"

namespace sketch::gui {

Session::Session(QObject* parent) : QObject(parent) {}

WorldBounds Session::bounds() const {
  WorldBounds b;
  for (std::size_t i = 0; i < scans_.size(); ++i) {
    const BBox local = scans_[i].mesh->bounds();
    if (local.empty()) continue;
    const AffineTransform t =
        document_.meshes[i].transform * AffineTransform::translation(scans_[i].mesh->origin);
    for (int c = 0; c < 8; ++c) {
      const Vec3d corner{(c & 1) ? local.upper.x : local.lower.x,
                         (c & 2) ? local.upper.y : local.lower.y,
                         (c & 4) ? local.upper.z : local.lower.z};
      b.grow(t.apply_point(corner));
    }
  }
  for (const DocumentPlane& p : document_.planes)
    if (p.plane.bounded() || b.empty()) b.grow(p.plane.point);
  return b;
}

void Session::rebuild_scene() {
  Scene scene;
  for (std::size_t i = 0; i < scans_.size(); ++i)
    scene.add_mesh(scans_[i].mesh, scans_[i].bvh, document_.meshes[i].transform);
  for (const DocumentPlane& p : document_.planes)
    scene.add_plane(p.plane);
  scene_ = std::move(scene);
}

void Session::reset(Document document, std::vector<LoadedScan> scans, const QString& path) {
  document_ = std::move(document);
  scans_ = std::move(scans);
  path_ = path;
  active_plane = 0;
  undo_.clear();
  rebuild_scene();
  emit meshes_changed();
  emit planes_changed();
  emit strokes_changed();
}

void Session::save(const QString& path) {
  save_document(document_, path.toStdString());
  path_ = path;
  undo_.setClean();
}

int Session::active_plane_surface() const {
  return plane_surface(scene_, active_plane).value_or(-1);
}

std::optional<std::size_t> Session::stroke_at(const Camera& view, double x, double y,
                                              double radius_px) const {
  return stroke_under_pointer(document_.strokes, view, x, y, radius_px);
}

void Session::insert_stroke(std::size_t index, DrawnStroke stroke) {
  document_.strokes.insert(document_.strokes.begin() + static_cast<long>(index), std::move(stroke));
  emit strokes_changed();
}

DrawnStroke Session::remove_stroke(std::size_t index) {
  DrawnStroke s = std::move(document_.strokes[index]);
  document_.strokes.erase(document_.strokes.begin() + static_cast<long>(index));
  emit strokes_changed();
  return s;
}

void Session::replace_stroke(std::size_t index, DrawnStroke stroke) {
  document_.strokes[index] = std::move(stroke);
  emit strokes_changed();
}

std::optional<std::size_t> Session::markup_index(int id) const {
  const auto& markups = document_.markups;
  for (std::size_t i = 0; i < markups.size(); ++i)
    if (markups[i].info.id == id) return i;
  return std::nullopt;
}

void Session::put_markup(int id, std::optional<Markup> markup) {
  auto& markups = document_.markups;
  const auto index = markup_index(id);
  if (!markup) {
    if (index) markups.erase(markups.begin() + static_cast<long>(*index));
  } else if (index) {
    markups[*index] = std::move(*markup);
  } else {
    const auto at = std::find_if(markups.begin(), markups.end(),
                                 [&](const Markup& m) { return m.info.id > markup->info.id; });
    markups.insert(at, std::move(*markup));
  }
  emit strokes_changed();
}

void Session::replace_curve(int id, SurfaceCurve curve) {
  for (SurfaceCurve& c : document_.curves)
    if (c.info.id == id) c = std::move(curve);
  emit strokes_changed();
}

void Session::set_info(int id, const AnnotationInfo& info) {
  if (AnnotationInfo* target = document_.annotation(id)) {
    *target = info;
    target->id = id;
  }
  emit strokes_changed();
}

void Session::set_categories(std::vector<Category> categories) {
  document_.categories = std::move(categories);
  emit strokes_changed();
}

void Session::rename_category(const std::string& from, const std::string& to) {
  sketch::rename_category(document_, from, to);
  emit strokes_changed();
}

void Session::set_unit(std::string unit) {
  document_.unit = std::move(unit);
  emit strokes_changed();
}

ImportedParts Session::imported_parts() const {
  return {document_.curves, document_.markups, document_.categories, document_.next_id,
          document_.unit};
}

void Session::set_imported_parts(ImportedParts parts) {
  document_.curves = std::move(parts.curves);
  document_.markups = std::move(parts.markups);
  document_.categories = std::move(parts.categories);
  document_.next_id = parts.next_id;
  document_.unit = std::move(parts.unit);
  emit strokes_changed();
}

void Session::set_planes(std::vector<DocumentPlane> planes) {
  document_.planes = std::move(planes);
  active_plane =
      std::clamp(active_plane, 0, std::max(0, static_cast<int>(document_.planes.size()) - 1));
  rebuild_scene();
  emit planes_changed();
}

void Session::add_scan(LoadedScan scan, DocumentMesh mesh) {
  scans_.push_back(std::move(scan));
  document_.meshes.push_back(std::move(mesh));
  rebuild_scene();
  emit meshes_changed();
}

void Session::remove_last_scan() {
  scans_.pop_back();
  document_.meshes.pop_back();
  rebuild_scene();
  emit meshes_changed();
}

}  // namespace sketch::gui
