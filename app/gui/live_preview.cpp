// SPDX-License-Identifier: GPL-3.0-or-later
#include "live_preview.h"

#include <algorithm>

#include "sketch/strokes/curve.h"

namespace sketch::gui {

LivePreview::LivePreview(const Camera& camera, const StrokeSettings& settings, std::size_t chunk)
    : camera_(camera), settings_(settings), chunk_(std::max<std::size_t>(chunk, 2)) {}

bool LivePreview::update(const ProjectedStroke& projected, const std::vector<PenSample>& samples,
                         std::size_t first_changed) {
  if (projected.pieces.empty()) {  // nothing placed yet
    const bool changed = !settled_.empty();
    settled_.clear();
    tail_.clear();
    started_ = false;
    return changed;
  }
  const StrokePiece& piece = projected.pieces.back();
  bool changed = false;
  if (!started_ || piece.first != piece_first_ || first_changed < chunk_first_) {
    // A new piece, or (placement "first hit depth") earlier samples placed anew: start over.
    started_ = true;
    piece_first_ = chunk_first_ = piece.first;
    tail_last_ = piece.first;
    changed = !settled_.empty();
    settled_.clear();
    tail_.clear();
  } else if (piece.last == tail_last_) {
    return false;  // a miss: the piece shown did not grow
  }
  while (piece.last - chunk_first_ >= chunk_) {
    const std::vector<Vec3d> done = fit(projected, samples, chunk_first_, chunk_first_ + chunk_);
    const auto skip = settled_.empty() || done.empty() ? 0 : 1;  // the shared end point
    settled_.insert(settled_.end(), done.begin() + skip, done.end());
    chunk_first_ += chunk_;
    changed = true;
  }
  tail_last_ = piece.last;
  if (piece.last > chunk_first_)
    tail_ = fit(projected, samples, chunk_first_, piece.last);
  else
    tail_.clear();  // the open chunk is the one point the last settled chunk ends at
  return changed;
}

std::vector<Vec3d> LivePreview::points() const {
  std::vector<Vec3d> all = settled_;
  const auto skip = all.empty() || tail_.empty() ? 0 : 1;
  all.insert(all.end(), tail_.begin() + skip, tail_.end());
  return all;
}

std::vector<Vec3d> LivePreview::fit(const ProjectedStroke& projected,
                                    const std::vector<PenSample>& samples, std::size_t first,
                                    std::size_t last) {
  // The chunk as a stroke of its own, so it is fitted exactly as fit_stroke fits a stroke (the
  // tolerance and spacing in pixels at the chunk's median depth).
  Stroke chunk{{}, camera_, settings_};
  ProjectedStroke placed;
  for (std::size_t i = first; i <= last && i < projected.points.size(); ++i) {
    if (!projected.points[i]) continue;
    chunk.samples.push_back(i < samples.size() ? samples[i] : PenSample{});
    placed.points.push_back(projected.points[i]);
  }
  const std::size_t n = placed.points.size();
  ++work_.fits;
  work_.points += n;
  work_.max_points = std::max(work_.max_points, n);
  if (n < 2) return n == 1 ? std::vector<Vec3d>{placed.points[0]->point} : std::vector<Vec3d>{};
  placed.pieces.push_back({0, n - 1});
  const auto pieces = evaluate_curve_geometry(fit_stroke(chunk, placed), 1.0, 4);
  std::vector<Vec3d> out;
  if (!pieces.empty())
    for (const CurvePoint& p : pieces.front())
      out.push_back(p.position);
  return out;
}

}  // namespace sketch::gui
