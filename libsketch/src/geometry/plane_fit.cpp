// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <stdexcept>

#include "sketch/geometry/plane.h"

namespace sketch {
namespace {

/// Eigen-decomposition of a symmetric 3x3 matrix by cyclic Jacobi rotations; columns of `v`
/// are the eigenvectors of the eigenvalues in `d`.
void symmetric_eigen(double a[3][3], double d[3], double v[3][3]) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      v[i][j] = i == j ? 1 : 0;
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    if (off < 1e-30) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (std::abs(a[p][q]) < 1e-300) continue;
        const double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        const double t = (theta >= 0 ? 1 : -1) / (std::abs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (int k = 0; k < 3; ++k) {  // A <- A J
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {  // A <- J^T A
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
  }
  for (int i = 0; i < 3; ++i)
    d[i] = a[i][i];
}

}  // namespace

DrawingPlane fit_plane(std::span<const Vec3d> points) {
  if (points.size() < 3) throw std::invalid_argument("a plane needs at least 3 points");
  Vec3d c{};
  for (const Vec3d& p : points)
    c += p;
  c = c / static_cast<double>(points.size());
  double cov[3][3] = {};
  for (const Vec3d& p : points) {
    const Vec3d d = p - c;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        cov[i][j] += d[i] * d[j];
  }
  double eig[3], vec[3][3];
  symmetric_eigen(cov, eig, vec);
  int lo = 0, hi = 0;
  for (int i = 1; i < 3; ++i) {
    if (eig[i] < eig[lo]) lo = i;
    if (eig[i] > eig[hi]) hi = i;
  }
  const int mid = 3 - lo - hi;
  // Collinear points spread in one direction only: no plane is defined.
  if (!(eig[mid] > 1e-12 * eig[hi])) throw std::invalid_argument("the points are collinear");
  DrawingPlane plane;
  plane.point = c;
  plane.normal = normalize(Vec3d{vec[0][lo], vec[1][lo], vec[2][lo]});
  plane.u_axis = normalize(Vec3d{vec[0][hi], vec[1][hi], vec[2][hi]});
  return plane;
}

}  // namespace sketch
