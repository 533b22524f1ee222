// SPDX-License-Identifier: GPL-3.0-or-later
// sketch3d-cli bench --mesh M [--rays R | --kind stroke|mixed|random --count N]
//   [--engines a,b,...] [--threads T] [--build-threads B] [--reps K] [--edge-rays E] [--json]
//
// Loads the mesh once, then for each of K repetitions builds and runs every engine in turn (the
// starting engine rotates, so noise from other jobs on the machine spreads over all of them),
// keeping one engine's structure alive at a time. Reports medians.
#include <algorithm>
#include <chrono>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <time.h>

#include "bench/bench_results.h"
#include "bench/engine.h"
#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/mesh_setup.h"
#include "cli/ray_file.h"
#include "ray_sets/ray_set.h"

namespace sketch::bench {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// CPU time of this thread or of the whole process, in ms. On a machine shared with other jobs
/// a descheduled process loses wall time but not CPU time, so single-threaded work is timed by
/// CPU time (cache interference from the other jobs remains).
double cpu_ms(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

/// Wall time for parallel work, CPU time of the calling thread (or process) otherwise.
class Stopwatch {
 public:
  Stopwatch(bool wall, clockid_t clock) : wall_(wall), clock_(clock) {
    start_wall_ = Clock::now();
    start_cpu_ = cpu_ms(clock_);
  }
  double ms() const { return wall_ ? ms_since(start_wall_) : cpu_ms(clock_) - start_cpu_; }

 private:
  bool wall_;
  clockid_t clock_;
  Clock::time_point start_wall_;
  double start_cpu_;
};

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

int positive_int_option(const cli::Arguments& args, const std::string& name, int fallback) {
  const auto v = args.value(name);
  if (!v) return fallback;
  try {
    const int n = std::stoi(*v);
    if (n >= 1) return n;
  } catch (const std::exception&) {
  }
  throw cli::UsageError("--" + name + " must be a positive integer, not '" + *v + "'");
}

/// Casts `rays` with `threads` threads over contiguous chunks (one thread: in the caller).
void cast_parallel(const Engine& engine, std::span<const Ray> rays, std::span<CastResult> out,
                   int threads) {
  if (threads <= 1 || !engine.thread_safe() || rays.size() < 2) {
    engine.cast(rays, out);
    return;
  }
  std::vector<std::thread> pool;
  const std::size_t chunk = (rays.size() + threads - 1) / threads;
  for (int t = 0; t < threads; ++t) {
    const std::size_t b = std::min(rays.size(), t * chunk);
    const std::size_t e = std::min(rays.size(), b + chunk);
    pool.emplace_back([&, b, e] { engine.cast(rays.subspan(b, e - b), out.subspan(b, e - b)); });
  }
  for (auto& th : pool)
    th.join();
}

/// Median time to project one stroke end to end: display points -> rays -> hits.
double stroke_ms(const Engine& engine, const std::vector<rays::ScreenStroke>& strokes) {
  std::vector<double> times;
  std::vector<Ray> stroke_rays;
  std::vector<CastResult> out(rays::kStrokeSamples);
  for (const rays::ScreenStroke& s : strokes) {
    const auto start = Clock::now();
    stroke_rays.clear();
    rays::append_rays(s, stroke_rays);
    engine.cast(stroke_rays, std::span(out).first(stroke_rays.size()));
    times.push_back(ms_since(start));
  }
  return median(times);
}

}  // namespace
}  // namespace sketch::bench

namespace sketch::cli {

int run_bench(const std::vector<std::string>& argv) {
  using namespace sketch::bench;
  const Arguments args(
      argv,
      {"mesh", "rays", "kind", "count", "engines", "threads", "build-threads", "reps", "edge-rays"},
      {"json"});
  const std::string mesh_path = args.required("mesh");
  const int threads = positive_int_option(args, "threads", 1);
  const int build_threads = positive_int_option(args, "build-threads", threads);
  const int reps = positive_int_option(args, "reps", 5);
  const int edge_count = positive_int_option(args, "edge-rays", 10000);
  const bool json = args.flag("json");
  if (args.value("rays") && (args.value("kind") || args.value("count")))
    throw UsageError("give either --rays or --kind/--count, not both");

  BenchReport report;
  report.available = available_engines();
  std::vector<std::string> names =
      args.value("engines") ? split_list(*args.value("engines")) : report.available;
  std::vector<std::unique_ptr<Engine>> engines;
  for (const std::string& n : names) {
    auto e = make_engine(n);
    if (!e) {
      const auto known = known_engines();
      const bool is_known = std::find(known.begin(), known.end(), n) != known.end();
      std::string have;
      for (const auto& a : report.available)
        have += " " + a;
      throw UsageError("engine '" + n + "' " +
                       (is_known ? "was not compiled into this build" : "is unknown") +
                       "; this build has:" + have);
    }
    engines.push_back(std::move(e));
  }

  const app::LoadedMesh loaded = load_mesh_reporting(mesh_path);
  const TriangleMesh& mesh = loaded.mesh;
  rays::RaySet set;
  if (const auto path = args.value("rays")) {
    report.kind = "file";
    for (const RayD& r : read_rays_file(*path))
      set.rays.push_back(r.to_float());
  } else {
    const std::string name = args.value("kind").value_or("stroke");
    const auto kind = rays::parse_ray_kind(name);
    if (!kind || (*kind != rays::RayKind::stroke && *kind != rays::RayKind::mixed &&
                  *kind != rays::RayKind::random))
      throw UsageError("--kind must be stroke, mixed or random, not '" + name + "'");
    report.kind = rays::ray_kind_name(*kind);
    const int count = positive_int_option(args, "count", 100000);
    set = rays::make_ray_set(*kind, mesh, static_cast<std::size_t>(count));
  }
  const std::vector<Ray> edge_rays =
      rays::facing_edge_rays(mesh, static_cast<std::size_t>(edge_count)).rays;

  report.mesh = mesh_path;
  report.triangles = mesh.triangle_count();
  report.mesh_bytes =
      mesh.positions.size() * sizeof(Vec3f) + mesh.triangles.size() * sizeof(mesh.triangles[0]);
  report.rays = set.rays.size();
  report.threads = threads;
  report.build_threads = build_threads;
  report.repetitions = reps;
  report.edge_rays = edge_rays.size();
  report.engines.resize(engines.size());
  std::vector<std::vector<CastResult>> first_results(engines.size());
  std::vector<std::vector<double>> stroke_runs(engines.size());

  std::vector<CastResult> results(set.rays.size()), edge_results(edge_rays.size());
  for (int rep = 0; rep < reps; ++rep) {
    for (std::size_t j = 0; j < engines.size(); ++j) {
      const std::size_t i = (j + rep) % engines.size();  // rotate who goes first
      Engine& engine = *engines[i];
      EngineResult& r = report.engines[i];
      r.name = names[i];
      if (!json)
        std::cerr << "bench: repetition " << rep + 1 << "/" << reps << ": " << r.name << "\n";
      const Stopwatch build_watch(build_threads > 1, CLOCK_PROCESS_CPUTIME_ID);
      engine.build(mesh, build_threads);
      r.build_ms_runs.push_back(build_watch.ms());
      const Stopwatch cast_watch(threads > 1, CLOCK_THREAD_CPUTIME_ID);
      cast_parallel(engine, set.rays, results, threads);
      const double ms = cast_watch.ms();
      r.mrays_runs.push_back(ms > 0 ? set.rays.size() / (ms * 1e3) : 0);
      if (!set.strokes.empty()) stroke_runs[i].push_back(stroke_ms(engine, set.strokes));
      if (rep == 0) {
        r.bytes = engine.bytes();
        r.hits = static_cast<std::size_t>(
            std::count_if(results.begin(), results.end(), [](auto& c) { return c.hit; }));
        first_results[i] = results;
        engine.cast(edge_rays, edge_results);
        r.edge_false_misses = static_cast<std::size_t>(std::count_if(
            edge_results.begin(), edge_results.end(), [](auto& c) { return !c.hit; }));
      }
      engine.release();
    }
  }
  for (std::size_t i = 0; i < engines.size(); ++i) {
    EngineResult& r = report.engines[i];
    r.build_ms = median(r.build_ms_runs);
    r.mrays_per_s = median(r.mrays_runs);
    if (!stroke_runs[i].empty()) r.stroke_ms = median(stroke_runs[i]);
    for (std::size_t k = 0; k < set.rays.size(); ++k) {
      const CastResult& a = first_results[0][k];
      const CastResult& b = first_results[i][k];
      if (a.hit != b.hit)
        ++r.disagreements;
      else if (a.hit && a.triangle != b.triangle)
        ++r.triangle_differences;
    }
  }
  if (json)
    print_json(report, std::cout);
  else
    print_table(report, std::cout);
  return 0;
}

}  // namespace sketch::cli
