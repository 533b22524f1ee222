// SPDX-License-Identifier: GPL-3.0-or-later
// What one bench run measured, per engine, and how it is printed (a table or one JSON object).
#pragma once

#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace sketch::bench {

struct EngineResult {
  std::string name;
  double build_ms = 0;     ///< median over repetitions
  double mrays_per_s = 0;  ///< median over repetitions
  double stroke_ms = -1;   ///< median time to project one 1000-sample stroke (stroke kind)
  std::size_t hits = 0;
  std::size_t bytes = 0;                 ///< 0 when the library cannot tell
  std::size_t disagreements = 0;         ///< rays whose hit/miss differs from the first engine
  std::size_t triangle_differences = 0;  ///< both hit, different triangle
  std::size_t edge_false_misses = 0;
  std::vector<double> build_ms_runs, mrays_runs;
};

struct BenchReport {
  std::string mesh;
  std::size_t triangles = 0;
  std::size_t mesh_bytes = 0;  ///< positions and index triples of the loaded mesh
  std::size_t rays = 0;
  std::string kind;
  int threads = 1;
  int build_threads = 1;
  int repetitions = 0;
  std::size_t edge_rays = 0;
  std::vector<std::string> available;
  std::vector<EngineResult> engines;
};

double median(std::vector<double> v);
void print_table(const BenchReport& report, std::ostream& out);
void print_json(const BenchReport& report, std::ostream& out);

}  // namespace sketch::bench
