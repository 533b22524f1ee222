// SPDX-License-Identifier: GPL-3.0-or-later
// sketch3d-cli subcommands. Each returns the process exit status; UsageError and
// MeshFileError escaping them become exit status 2 in main.
#pragma once

#include <string>
#include <vector>

namespace sketch::cli {

int run_raycast(const std::vector<std::string>& args);
int run_info(const std::vector<std::string>& args);
int run_hid(const std::vector<std::string>& args);  // hid list|replay|record (docs/tablet.md)
// Strokes into curves (docs/strokes.md).
int run_project(const std::vector<std::string>& args);
int run_fit(const std::vector<std::string>& args);
int run_export(const std::vector<std::string>& args);
int run_edit(const std::vector<std::string>& args);  // a drawn curve's knot moved (docs/editing.md)
// Annotations (docs/annotations.md).
int run_measure(const std::vector<std::string>& args);
int run_region(const std::vector<std::string>& args);
int run_import(const std::vector<std::string>& args);  // Slicer markups, MeshLab PickPoints
int run_transfer(const std::vector<std::string>& args);
// Exact shortest paths on a mesh (app/geodesic, docs/geodesics.md).
int run_geodesic(const std::vector<std::string>& args);
int run_distance(const std::vector<std::string>& args);  // heat-method distance fields
// Defined in app/bench, present when built with SKETCH_BUILD_BENCH (SKETCH_HAVE_BENCH).
int run_bench(const std::vector<std::string>& args);
int run_bench_mesh(const std::vector<std::string>& args);

}  // namespace sketch::cli
