#include "replay.h"

#include <cstdio>

#include "main_window.h"
#include "sketch/stroke_csv.h"
#include "stroke_tool.h"

namespace sketch::gui {

void replay_stroke(MainWindow& window, const std::vector<PenSample>& samples) {
  if (samples.empty()) return;
  StrokeTool& tool = window.stroke_tool();
  tool.begin(samples.front(), window.view().camera());
  for (std::size_t i = 1; i < samples.size(); ++i)
    tool.add(samples[i]);
  tool.finish();
  const LatencyStats l = tool.last_latency(), r = tool.last_render_time();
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
