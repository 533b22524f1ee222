// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/strokes/projection.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sketch {

std::size_t ProjectedStroke::hit_count() const {
  return static_cast<std::size_t>(
      std::count_if(points.begin(), points.end(), [](const auto& p) { return p.has_value(); }));
}

StrokeProjector::StrokeProjector(const Scene& scene, const Camera& camera,
                                 const StrokeSettings& settings)
    : scene_(scene), rays_(camera), settings_(settings) {
  mesh_filter_ = SurfaceFilter::meshes_only();
  plane_filter_ = SurfaceFilter::planes_only();
  mesh_filter_.only = plane_filter_.only = any_filter_.only = settings.surfaces;
}

double StrokeProjector::depth_of(const Vec3d& p) const {
  return dot(p - rays_.camera().position, rays_.frame().w);
}

std::optional<SurfaceHit> StrokeProjector::on_view_plane(const RayD& ray, double depth) const {
  // The plane {p : (p - position) . w = depth}, facing the camera.
  const Vec3d& w = rays_.frame().w;
  const double denom = dot(ray.direction, w);
  if (!(denom > 0)) return std::nullopt;
  const double t = (depth - dot(ray.origin - rays_.camera().position, w)) / denom;
  if (!(t > 0) || !std::isfinite(t)) return std::nullopt;
  SurfaceHit h;
  h.surface = kViewPlane;
  h.t = t;
  h.point = ray.at(t);
  h.normal = -w;
  return h;
}

void StrokeProjector::cast(std::span<const RayD> rays,
                           std::span<std::optional<SurfaceHit>> hits) const {
  switch (settings_.placement) {
    case Placement::meshes:
      scene_.intersect_all(rays, hits, mesh_filter_);
      return;
    case Placement::plane:
      scene_.intersect_all(rays, hits, plane_filter_);
      return;
    case Placement::meshes_then_plane:
      scene_.intersect_all(rays, hits, mesh_filter_);
      for (std::size_t i = 0; i < rays.size(); ++i)
        if (!hits[i]) hits[i] = scene_.intersect(rays[i], plane_filter_);
      return;
    case Placement::first_hit_depth:
      scene_.intersect_all(rays, hits, any_filter_);
      return;
  }
}

void StrokeProjector::append(std::size_t index, const std::optional<SurfaceHit>& point,
                             bool new_piece) {
  result_.points[index] = point;
  if (!point) {
    piece_open_ = false;
    return;
  }
  if (!piece_open_ || new_piece || result_.pieces.empty()) {
    result_.pieces.push_back({index, index});
    piece_open_ = true;
  } else {
    result_.pieces.back().last = index;
  }
}

std::size_t StrokeProjector::add(const PenSample& sample) {
  const RayD ray = rays_.ray(sample.x, sample.y);
  std::optional<SurfaceHit> hit;
  // Once "first hit depth" has its plane, no sample needs the scene.
  if (!(settings_.placement == Placement::first_hit_depth && view_depth_))
    cast(std::span(&ray, 1), std::span(&hit, 1));
  return place(sample, ray, hit);
}

void StrokeProjector::add_all(std::span<const PenSample> samples) {
  if (settings_.placement == Placement::first_hit_depth) {
    // Only the samples up to the first hit need the scene.
    for (const PenSample& s : samples)
      add(s);
    return;
  }
  std::vector<RayD> rays(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i)
    rays[i] = rays_.ray(samples[i].x, samples[i].y);
  std::vector<std::optional<SurfaceHit>> hits(samples.size());
  cast(rays, hits);
  for (std::size_t i = 0; i < samples.size(); ++i)
    place(samples[i], rays[i], hits[i]);
}

std::size_t StrokeProjector::place(const PenSample& sample, const RayD& ray,
                                   const std::optional<SurfaceHit>& hit) {
  const std::size_t index = samples_.size();
  samples_.push_back(sample);
  result_.points.emplace_back();

  if (settings_.placement == Placement::first_hit_depth) {
    if (view_depth_) {
      append(index, on_view_plane(ray, *view_depth_), false);
      return index;
    }
    if (!hit) return index;
    // The plane is found: every sample so far lands on it.
    view_depth_ = depth_of(hit->point);
    result_.pieces.clear();
    piece_open_ = false;
    for (std::size_t i = 0; i < index; ++i) {
      const PenSample& s = samples_[i];
      append(i, on_view_plane(rays_.ray(s.x, s.y), *view_depth_), false);
    }
    SurfaceHit on_plane = *hit;  // exactly on the plane by construction: keep it, unattached
    on_plane.surface = kViewPlane;
    on_plane.triangle = -1;
    on_plane.b1 = on_plane.b2 = 0;
    on_plane.normal = -rays_.frame().w;
    append(index, on_plane, false);
    return 0;
  }

  if (hit) {
    bool jump = false;
    const double depth = depth_of(hit->point);
    if (piece_open_ && last_hit_depth_ && index > 0) {
      const PenSample& prev = samples_[index - 1];
      const double moved = std::hypot(sample.x - prev.x, sample.y - prev.y);
      const double allowed = settings_.depth_jump_px *
                             rays_.camera().pixel_footprint(std::max(*last_hit_depth_, 0.0)) *
                             std::max(1.0, moved);
      jump = std::abs(depth - *last_hit_depth_) > allowed;
    }
    last_hit_depth_ = depth;
    append(index, hit, jump);
    return index;
  }
  if (settings_.on_miss == OnMiss::plane && piece_open_ && last_hit_depth_) {
    append(index, on_view_plane(ray, *last_hit_depth_), false);
    return index;
  }
  append(index, std::nullopt, false);
  return index;
}

ProjectedStroke project_stroke(const Scene& scene, const Stroke& stroke) {
  StrokeProjector projector(scene, stroke.camera, stroke.settings);
  projector.add_all(stroke.samples);
  return projector.take();
}

Vec3d display_point(const SurfaceHit& hit, const Camera& camera, const StrokeSettings& settings) {
  if (hit.surface == kViewPlane) return hit.point;
  const double depth = dot(hit.point - camera.position, camera.frame().w);
  return hit.point +
         hit.normal * (settings.display_offset_px * camera.pixel_footprint(std::max(depth, 0.0)));
}

}  // namespace sketch
