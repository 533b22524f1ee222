// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench/bench_results.h"

#include <algorithm>
#include <cstdio>

namespace sketch::bench {
namespace {

const EngineResult* find(const BenchReport& r, const std::string& name) {
  for (const EngineResult& e : r.engines)
    if (e.name == name) return &e;
  return nullptr;
}

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

std::string number(double v, const char* format = "%.4g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void print_table(const BenchReport& r, std::ostream& out) {
  const EngineResult* embree = find(r, "embree");
  char line[512];
  out << "mesh " << r.mesh << ": " << r.triangles << " triangles; " << r.rays << " " << r.kind
      << " rays; query threads " << r.threads << ", build threads " << r.build_threads << "; "
      << r.repetitions << " repetitions, engines alternating; medians\n";
  out << "times: " << (r.threads > 1 ? "wall clock" : "CPU time of the casting thread")
      << " for queries and strokes, "
      << (r.build_threads > 1 ? "wall clock" : "CPU time of the process") << " for builds\n";
  out << "engines in this build:";
  for (const auto& a : r.available)
    out << " " << a;
  out << "\n\n";
  std::snprintf(line, sizeof line, "%-14s %10s %9s %8s %9s %8s %8s %9s %8s %7s\n", "engine",
                "build ms", "Mrays/s", "hits", "MB", "B/tri", "speed", "build", "stroke", "edge");
  out << line;
  std::snprintf(line, sizeof line, "%-14s %10s %9s %8s %9s %8s %8s %9s %8s %7s\n", "", "", "", "",
                "", "", "/embree", "/embree", "ms", "misses");
  out << line;
  for (const EngineResult& e : r.engines) {
    const double per_tri = r.triangles ? double(e.bytes) / r.triangles : 0;
    const std::string speed = embree && embree->mrays_per_s > 0
                                  ? number(e.mrays_per_s / embree->mrays_per_s, "%.2fx")
                                  : "-";
    const std::string build =
        embree && embree->build_ms > 0 ? number(e.build_ms / embree->build_ms, "%.2fx") : "-";
    std::snprintf(line, sizeof line, "%-14s %10.1f %9.3f %8zu %9s %8s %8s %9s %8s %7zu\n",
                  e.name.c_str(), e.build_ms, e.mrays_per_s, e.hits,
                  e.bytes ? number(e.bytes / 1048576.0, "%.1f").c_str() : "n/a",
                  e.bytes ? number(per_tri, "%.1f").c_str() : "n/a", speed.c_str(), build.c_str(),
                  e.stroke_ms >= 0 ? number(e.stroke_ms, "%.3f").c_str() : "-",
                  e.edge_false_misses);
    out << line;
  }
  out << "\nmesh arrays: " << number(r.mesh_bytes / 1048576.0, "%.1f") << " MB ("
      << number(r.triangles ? double(r.mesh_bytes) / r.triangles : 0, "%.1f")
      << " B/tri); edge column: false misses on " << r.edge_rays
      << " rays aimed at interior edges (exactly, they all hit)\n";
  if (!r.engines.empty()) {
    out << "agreement with " << r.engines.front().name << ":";
    for (std::size_t i = 1; i < r.engines.size(); ++i)
      out << " " << r.engines[i].name << " " << r.engines[i].disagreements << " hit/miss, "
          << r.engines[i].triangle_differences << " triangle;";
    out << "\n";
  }
}

void print_json(const BenchReport& r, std::ostream& out) {
  const EngineResult* embree = find(r, "embree");
  out << "{\"mesh\": " << json_string(r.mesh) << ", \"triangles\": " << r.triangles
      << ", \"mesh_bytes\": " << r.mesh_bytes << ", \"rays\": " << r.rays
      << ", \"kind\": " << json_string(r.kind) << ", \"threads\": " << r.threads
      << ", \"build_threads\": " << r.build_threads
      << ", \"query_clock\": " << (r.threads > 1 ? "\"wall\"" : "\"thread_cpu\"")
      << ", \"build_clock\": " << (r.build_threads > 1 ? "\"wall\"" : "\"process_cpu\"")
      << ", \"repetitions\": " << r.repetitions << ", \"edge_rays\": " << r.edge_rays
      << ", \"available\": [";
  for (std::size_t i = 0; i < r.available.size(); ++i)
    out << (i ? ", " : "") << json_string(r.available[i]);
  out << "], \"engines\": [";
  for (std::size_t i = 0; i < r.engines.size(); ++i) {
    const EngineResult& e = r.engines[i];
    const bool ratio = embree && embree->mrays_per_s > 0;
    const bool build_ratio = embree && embree->build_ms > 0;
    out << (i ? ", " : "") << "{\"name\": " << json_string(e.name)
        << ", \"build_ms\": " << number(e.build_ms)
        << ", \"mrays_per_s\": " << number(e.mrays_per_s) << ", \"hits\": " << e.hits
        << ", \"bytes\": " << (e.bytes ? std::to_string(e.bytes) : "null")
        << ", \"ratio_to_embree\": "
        << (ratio ? number(e.mrays_per_s / embree->mrays_per_s) : "null")
        << ", \"build_ratio_to_embree\": "
        << (build_ratio ? number(e.build_ms / embree->build_ms) : "null")
        << ", \"stroke_ms\": " << (e.stroke_ms >= 0 ? number(e.stroke_ms) : "null")
        << ", \"edge_false_misses\": " << e.edge_false_misses
        << ", \"disagreements\": " << e.disagreements
        << ", \"triangle_differences\": " << e.triangle_differences << "}";
  }
  out << "]}\n";
}

}  // namespace sketch::bench
