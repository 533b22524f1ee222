// SPDX-License-Identifier: BSD-3-Clause
// Shared scenes, cameras and strokes for the stroke tests.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "sketch/camera/camera.h"
#include "sketch/geometry/vec.h"
#include "sketch/mesh/mesh.h"
#include "sketch/strokes/curve_fitting.h"
#include "sketch/strokes/stroke.h"

namespace sketch::testing {

/// An n x n grid of quads (2 n^2 triangles) on z = 0 covering [-s, s]^2.
std::shared_ptr<TriangleMesh> grid_mesh(int n, float s);
/// A UV sphere of radius r at the origin.
std::shared_ptr<TriangleMesh> sphere_mesh(int rings, int segments, float r);

/// Perspective camera at (0, 0, distance) looking at the origin, 400 x 300 pixels.
Camera looking_down(double distance = 5, double view_angle = 30);

/// The camera contract's ray, written out here from DESIGN.md (not through Camera::ray), so
/// that projection is checked against an independent implementation.
void contract_ray(const Camera& c, double x, double y, Vec3d& origin, Vec3d& direction);

/// A wavy stroke across the viewport: n samples, pressure varying, time 1 ms apart.
std::vector<PenSample> wavy_samples(const Camera& c, int n, double amplitude_px = 40);

/// A scratch folder removed at the end of the test.
class TempFolder {
 public:
  TempFolder();
  ~TempFolder();
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  std::filesystem::path file(const std::string& name) const { return path_ / name; }
  std::string write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

std::string read_file_text(const std::filesystem::path& path);

/// Distance from q to the nearest point of any segment of the curve.
double distance_to_curve(const std::vector<FittedSegment>& segments, const Vec3d& q);

}  // namespace sketch::testing
