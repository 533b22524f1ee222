// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/tablet/area_mapping.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sketch::tablet {

Rotation rotation_from_degrees(int degrees) {
  switch (degrees) {
    case 0:
      return Rotation::r0;
    case 90:
      return Rotation::r90;
    case 180:
      return Rotation::r180;
    case 270:
      return Rotation::r270;
    default:
      throw std::invalid_argument("rotation " + std::to_string(degrees) +
                                  " is not 0, 90, 180 or 270");
  }
}

double tablet_aspect(const PenReportLayout& l) {
  const double px = double(l.x.physical_max - l.x.physical_min);
  const double py = double(l.y.physical_max - l.y.physical_min);
  if (l.x.has_physical() && l.y.has_physical() && l.x.unit == l.y.unit && px > 0 && py > 0)
    return px / py;
  const double lx = double(l.x.logical_max - l.x.logical_min);
  const double ly = double(l.y.logical_max - l.y.logical_min);
  return lx > 0 && ly > 0 ? lx / ly : 1.0;
}

namespace {

bool quarter_turn(Rotation r) {
  return r == Rotation::r90 || r == Rotation::r270;
}

}  // namespace

AreaMapping::AreaMapping(const AreaMappingSettings& s) : settings_(s) {
  const TabletArea& a = s.area;
  if (!(a.u1 > a.u0) || !(a.v1 > a.v0) || a.u0 < 0 || a.v0 < 0 || a.u1 > 1 || a.v1 > 1)
    throw std::invalid_argument("tablet area must satisfy 0 <= u0 < u1 <= 1, 0 <= v0 < v1 <= 1");
  if (!(s.target.width > 0) || !(s.target.height > 0) || !std::isfinite(s.target.width) ||
      !std::isfinite(s.target.height))
    throw std::invalid_argument("display target must have a positive width and height");
  if (!(s.tablet_aspect > 0) || !std::isfinite(s.tablet_aspect))
    throw std::invalid_argument("tablet aspect must be positive");
  active_ = s.target;
  if (s.preserve_aspect) {
    double aspect = s.tablet_aspect * (a.u1 - a.u0) / (a.v1 - a.v0);
    if (quarter_turn(s.rotation)) aspect = 1 / aspect;
    const double target_aspect = s.target.width / s.target.height;
    if (aspect > target_aspect) {
      active_.height = s.target.width / aspect;
      active_.y = s.target.y + (s.target.height - active_.height) / 2;
    } else {
      active_.width = s.target.height * aspect;
      active_.x = s.target.x + (s.target.width - active_.width) / 2;
    }
  }
}

void AreaMapping::to_user(double u, double v, double& a, double& b) const {
  const TabletArea& r = settings_.area;
  const double su = std::clamp((u - r.u0) / (r.u1 - r.u0), 0.0, 1.0);
  const double sv = std::clamp((v - r.v0) / (r.v1 - r.v0), 0.0, 1.0);
  switch (settings_.rotation) {
    case Rotation::r0:
      a = su, b = sv;
      break;
    case Rotation::r90:
      a = 1 - sv, b = su;
      break;
    case Rotation::r180:
      a = 1 - su, b = 1 - sv;
      break;
    case Rotation::r270:
      a = sv, b = 1 - su;
      break;
  }
}

void AreaMapping::map(double u, double v, double& x, double& y) const {
  double a = 0, b = 0;
  to_user(u, v, a, b);
  x = active_.x + a * active_.width;
  y = active_.y + (1 - b) * active_.height;  // b runs down, display y runs up
}

void AreaMapping::map_tilt(double tu, double tv, double& tx, double& ty) const {
  double ta = tu, tb = tv;  // in the user's frame: a right, b down
  switch (settings_.rotation) {
    case Rotation::r0:
      break;
    case Rotation::r90:
      ta = -tv, tb = tu;
      break;
    case Rotation::r180:
      ta = -tu, tb = -tv;
      break;
    case Rotation::r270:
      ta = tv, tb = -tu;
      break;
  }
  tx = ta;
  ty = -tb;
}

PenSample to_pen_sample(const TabletReport& r, const AreaMapping& m, const PressureCurve& curve,
                        double time_origin) {
  PenSample s;
  m.map(r.u, r.v, s.x, s.y);
  m.map_tilt(r.tilt_x, r.tilt_y, s.tilt_x, s.tilt_y);
  s.pressure = curve(r.pressure);
  s.time = r.time - time_origin;
  return s;
}

}  // namespace sketch::tablet
