// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/geometry/affine_transform.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sketch {

AffineTransform AffineTransform::translation(const Vec3d& t) {
  AffineTransform a;
  a.m[3] = t.x;
  a.m[7] = t.y;
  a.m[11] = t.z;
  return a;
}

AffineTransform AffineTransform::rotation(const Vec3d& axis, double degrees) {
  const Vec3d k = normalize(axis);
  const double r = degrees * std::numbers::pi / 180.0;
  const double c = std::cos(r), s = std::sin(r), C = 1 - c;
  AffineTransform a;
  a.m = {c + k.x * k.x * C,       k.x * k.y * C - k.z * s, k.x * k.z * C + k.y * s, 0,
         k.y * k.x * C + k.z * s, c + k.y * k.y * C,       k.y * k.z * C - k.x * s, 0,
         k.z * k.x * C - k.y * s, k.z * k.y * C + k.x * s, c + k.z * k.z * C,       0};
  return a;
}

AffineTransform AffineTransform::scaling(double s) {
  AffineTransform a;
  a.m[0] = a.m[5] = a.m[10] = s;
  return a;
}

Vec3d AffineTransform::apply_point(const Vec3d& p) const {
  return {m[0] * p.x + m[1] * p.y + m[2] * p.z + m[3], m[4] * p.x + m[5] * p.y + m[6] * p.z + m[7],
          m[8] * p.x + m[9] * p.y + m[10] * p.z + m[11]};
}

Vec3d AffineTransform::apply_vector(const Vec3d& v) const {
  return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[4] * v.x + m[5] * v.y + m[6] * v.z,
          m[8] * v.x + m[9] * v.y + m[10] * v.z};
}

Vec3d AffineTransform::apply_normal(const Vec3d& n) const {
  // The inverse transpose is the cofactor matrix over the determinant; the scale does not
  // matter for a direction, but the sign does (a mirror flips the normal).
  const Vec3d r0{m[0], m[1], m[2]}, r1{m[4], m[5], m[6]}, r2{m[8], m[9], m[10]};
  const Vec3d c0 = cross(r1, r2), c1 = cross(r2, r0), c2 = cross(r0, r1);
  const Vec3d out{dot(c0, n), dot(c1, n), dot(c2, n)};
  return determinant() < 0 ? -out : out;
}

double AffineTransform::determinant() const {
  return m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
         m[2] * (m[4] * m[9] - m[5] * m[8]);
}

AffineTransform AffineTransform::operator*(const AffineTransform& o) const {
  AffineTransform r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 4; ++j) {
      double v = m[4 * i + 0] * o.m[j] + m[4 * i + 1] * o.m[4 + j] + m[4 * i + 2] * o.m[8 + j];
      if (j == 3) v += m[4 * i + 3];
      r.m[4 * i + j] = v;
    }
  }
  return r;
}

AffineTransform AffineTransform::inverse() const {
  for (double v : m)
    if (!std::isfinite(v)) throw std::invalid_argument("transform has a non-finite entry");
  const double det = determinant();
  double scale = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      scale = std::max(scale, std::abs(m[4 * i + j]));
  if (!(std::abs(det) > 1e-300) || std::abs(det) <= 1e-14 * scale * scale * scale)
    throw std::invalid_argument("transform is singular");
  const Vec3d r0{m[0], m[1], m[2]}, r1{m[4], m[5], m[6]}, r2{m[8], m[9], m[10]};
  // Rows of the inverse of A are the cross products of A's rows' pairs (columns of adj(A)).
  const Vec3d c0 = cross(r1, r2) / det, c1 = cross(r2, r0) / det, c2 = cross(r0, r1) / det;
  AffineTransform inv;
  inv.m = {c0.x, c1.x, c2.x, 0, c0.y, c1.y, c2.y, 0, c0.z, c1.z, c2.z, 0};
  const Vec3d t = inv.apply_vector({m[3], m[7], m[11]});
  inv.m[3] = -t.x;
  inv.m[7] = -t.y;
  inv.m[11] = -t.z;
  return inv;
}

}  // namespace sketch
