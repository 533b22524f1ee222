// SPDX-License-Identifier: GPL-3.0-or-later
#include "replay.h"

#include <algorithm>
#include <cstdio>

#include "main_window.h"
#include "sketch/strokes/stroke_csv.h"
#include "sketch_view.h"
#include "stroke_tool.h"

namespace sketch::gui {

void replay_stroke(MainWindow& window, const std::vector<PenSample>& samples) {
  if (samples.empty()) return;
  StrokeTool& tool = window.stroke_tool();
  SketchView& view = window.view();
  const std::size_t renders_before = view.render_times().size();
  tool.begin(samples.front(), view.camera());
  for (std::size_t i = 1; i < samples.size(); ++i) {
    tool.add(samples[i]);
    // Software GL renders a big scan in tens of milliseconds or more: time every tenth frame,
    // apart from the latency (which excludes rendering).
    if (i % 10 == 0) view.render();
  }
  tool.finish();
  const auto& renders = view.render_times();
  const auto first = renders.begin() + static_cast<long>(std::min(renders_before, renders.size()));
  const LatencyStats l = tool.last_latency(), r = stats_of({first, renders.end()});
  std::fprintf(stderr,
               "sketch3d: replayed %zu samples; sample -> updated curve (projection + fit + VTK "
               "update): p50 %.3f ms, p95 %.3f ms, max %.3f ms; rendering the view: p50 %.3f ms, "
               "p95 %.3f ms; final project + fit of the whole stroke %.3f ms\n",
               l.samples, l.p50_ms, l.p95_ms, l.max_ms, r.p50_ms, r.p95_ms, tool.last_stroke_ms());
}

bool replay_stroke_file(MainWindow& window, const QString& path) {
  try {
    replay_stroke(window, read_stroke_csv_file(path.toStdString()));
    return true;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sketch3d: %s\n", e.what());
    return false;
  }
}

}  // namespace sketch::gui
