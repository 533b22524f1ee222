// SPDX-License-Identifier: GPL-3.0-or-later
#include "region_actors.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <bit>
#include <cstring>
#include <set>

#include "session.h"
#include "sketch_view.h"

namespace sketch::gui {
namespace {

/// Regions of annotations no longer in the document that stay cut, for undo and redo.
constexpr std::size_t kKeptHidden = 32;

/// FNV-1a over raw bytes, then mixed.
struct Hasher {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= p[i];
      h *= 1099511628211ull;
    }
  }
  template <typename T>
  void add(const T& v) {
    bytes(&v, sizeof v);
  }
  void add(const Vec3d& v) {
    add(v.x);
    add(v.y);
    add(v.z);
  }
};

bool on_mesh(const SurfacePath& path, const Scene& scene) {
  if (!path.closed || path.points.size() < 3) return false;
  const int s = path.points[0].surface;
  return s >= 0 && s < scene.surface_count() && scene.kind(s) == SurfaceKind::mesh;
}

Vec3d bounds_origin(const CutMesh& cut) {
  WorldBounds b;
  for (std::size_t t = 0; t < cut.triangles.size(); ++t)
    if (cut.inside[t])
      for (std::uint32_t v : cut.triangles[t])
        b.grow(cut.points[v]);
  return b.empty() ? Vec3d{} : choose_origin(b);
}

}  // namespace

Color region_color(const Document& document, const AnnotationInfo& info, const Color& own) {
  if (const Category* c = document.category(info.category)) return c->color;
  // Lightened: halfway to white, so that the fill reads as a tint of the stroke around it.
  const double k = 0.45;
  return {own.r + (1 - own.r) * k, own.g + (1 - own.g) * k, own.b + (1 - own.b) * k};
}

std::vector<RegionSource> region_sources(const Document& document, const Scene& scene,
                                         bool hidden_too) {
  std::vector<RegionSource> out;
  for (const DrawnStroke& s : document.strokes)
    if (s.closed && s.paths.size() == 1 && (hidden_too || document.shown(s.info)) &&
        on_mesh(s.paths[0], scene))
      out.push_back({s.info.id, &s.paths[0], s.region.value_or(RegionSide{}),
                     region_color(document, s.info, s.color)});
  for (const SurfaceCurve& c : document.curves)
    if ((hidden_too || document.shown(c.info)) && on_mesh(c.path, scene))
      out.push_back({c.info.id, &c.path, c.region.value_or(RegionSide{}),
                     region_color(document, c.info, c.color)});
  return out;
}

std::uint64_t region_key(const SurfacePath& path, const RegionSide& side, const Scene& scene) {
  Hasher h;
  const int surface = path.points.empty() ? -1 : path.points[0].surface;
  h.add(surface);
  if (surface >= 0 && surface < scene.surface_count() && scene.kind(surface) == SurfaceKind::mesh) {
    const TriangleMesh& mesh = scene.mesh(surface);
    h.add(reinterpret_cast<std::uintptr_t>(&mesh));
    h.add(mesh.triangle_count());
  }
  h.add(path.closed);
  h.add(path.points.size());
  for (const SurfaceHit& p : path.points) {
    h.add(p.surface);
    h.add(p.triangle);
    h.add(p.b1);
    h.add(p.b2);
    h.add(p.point);
  }
  h.add(side.seed.has_value());
  if (side.seed) {
    h.add(side.seed->surface);
    h.add(side.seed->triangle);
    h.add(side.seed->point);
  }
  return h.h;
}

vtkSmartPointer<vtkPolyData> inside_polydata(const CutMesh& cut, const Vec3d& origin) {
  // Only the points the inside faces use, renumbered.
  std::vector<vtkIdType> index(cut.points.size(), -1);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  for (std::size_t t = 0; t < cut.triangles.size(); ++t) {
    if (!cut.inside[t]) continue;
    vtkIdType ids[3];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = cut.triangles[t][static_cast<std::size_t>(k)];
      if (index[v] < 0) {
        const Vec3d p = cut.points[v] - origin;
        index[v] = points->InsertNextPoint(p.x, p.y, p.z);
      }
      ids[k] = index[v];
    }
    polys->InsertNextCell(3, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  return poly;
}

RegionActors::RegionActors(Session& session, SketchView& view, QObject* parent)
    : QObject(parent), session_(session), view_(view), renderer_(view.renderer()) {
  setObjectName("region_actors");
  observer_ = vtkSmartPointer<vtkCallbackCommand>::New();
  observer_->SetCallback(&RegionActors::on_render_start);
  observer_->SetClientData(this);
  observer_tag_ = renderer_->AddObserver(vtkCommand::StartEvent, observer_);
  connect(&session_, &Session::strokes_changed, this, &RegionActors::refresh);
  connect(&session_, &Session::meshes_changed, this, &RegionActors::refresh);
  refresh();
}

RegionActors::~RegionActors() {
  renderer_->RemoveObserver(observer_tag_);
  for (auto& [id, e] : entries_)
    if (e.actor && e.shown) renderer_->RemoveActor(e.actor);
}

void RegionActors::refresh() {
  const Document& doc = session_.document();
  const Scene& scene = session_.scene();
  const WorldBounds bounds = session_.bounds();
  const double scene_size = bounds.empty() ? 1.0 : length(bounds.diagonal());
  std::set<int> seen;
  for (const RegionSource& src : region_sources(doc, scene)) {
    seen.insert(src.id);
    const std::uint64_t key = region_key(*src.path, src.side, scene);
    auto found = entries_.find(src.id);
    if (found != entries_.end() && found->second.key == key && found->second.actor &&
        !found->second.shown) {
      renderer_->AddActor(found->second.actor);  // back (a redo): no need to cut again
    }
    if (found == entries_.end() || found->second.key != key) {
      if (found != entries_.end() && found->second.actor)
        renderer_->RemoveActor(found->second.actor);
      Entry e;
      e.key = key;
      ++cuts_;
      try {
        const Region region = cut_region(scene, *src.path, src.side, RegionDetail::cut_mesh);
        e.origin = bounds_origin(region.cut);
        e.polydata = inside_polydata(region.cut, e.origin);
      } catch (const RegionError& err) {
        emit message(tr("Annotation %1 bounds no region: %2").arg(src.id).arg(err.what()));
      } catch (const std::exception& err) {
        emit message(tr("Annotation %1: cannot cut its region: %2").arg(src.id).arg(err.what()));
      }
      if (e.polydata) {
        vtkNew<vtkPolyDataMapper> mapper;
        mapper->SetInputData(e.polydata);
        mapper->ScalarVisibilityOff();
        e.actor = vtkSmartPointer<vtkActor>::New();
        e.actor->SetMapper(mapper);
        e.actor->PickableOff();
        e.actor->SetPosition(e.origin.x, e.origin.y, e.origin.z);
        auto* prop = e.actor->GetProperty();
        prop->SetSpecular(0.1);
        prop->SetAmbient(0.15);
        renderer_->AddActor(e.actor);
      }
      e.shown = true;
      e.offset = 1e-3 * scene_size;
      found = entries_.insert_or_assign(src.id, std::move(e)).first;
    }
    found->second.shown = true;
    if (found->second.actor)
      found->second.actor->GetProperty()->SetColor(src.color.r, src.color.g, src.color.b);
  }
  // Regions of annotations gone (deleted, undone) are hidden but kept a while, for an undo or
  // redo that brings them back; the oldest hidden ones go first.
  std::size_t hidden = 0;
  for (auto it = entries_.rbegin(); it != entries_.rend(); ++it) {
    Entry& e = it->second;
    if (seen.count(it->first)) continue;
    if (e.shown && e.actor) renderer_->RemoveActor(e.actor);
    e.shown = false;
    ++hidden;
  }
  for (auto it = entries_.begin(); it != entries_.end() && hidden > kKeptHidden;) {
    if (it->second.shown) {
      ++it;
      continue;
    }
    it = entries_.erase(it);
    --hidden;
  }
  place_towards_camera();
  view_.request_render();
}

vtkActor* RegionActors::actor(int id) const {
  const auto it = entries_.find(id);
  return it == entries_.end() || !it->second.shown ? nullptr : it->second.actor.Get();
}

vtkPolyData* RegionActors::polydata(int id) const {
  const auto it = entries_.find(id);
  return it == entries_.end() || !it->second.shown ? nullptr : it->second.polydata.Get();
}

std::size_t RegionActors::count() const {
  std::size_t n = 0;
  for (const auto& [id, e] : entries_)
    n += e.actor && e.shown ? 1 : 0;
  return n;
}

void RegionActors::on_render_start(vtkObject*, unsigned long, void* self, void*) {
  static_cast<RegionActors*>(self)->place_towards_camera();
}

void RegionActors::place_towards_camera() {
  vtkCamera* camera = renderer_->GetActiveCamera();
  double d[3];
  camera->GetDirectionOfProjection(d);
  for (auto& [id, e] : entries_) {
    if (!e.actor || !e.shown) continue;
    // The patch lies on the mesh: drawn a little nearer the eye it always wins the depth test,
    // and a translation leaves its shape (and area) as it is.
    const Vec3d p = e.origin - Vec3d{d[0], d[1], d[2]} * e.offset;
    double now[3];
    e.actor->GetPosition(now);
    if (now[0] != p.x || now[1] != p.y || now[2] != p.z) e.actor->SetPosition(p.x, p.y, p.z);
  }
}

}  // namespace sketch::gui
