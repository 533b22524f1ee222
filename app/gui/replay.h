// SPDX-License-Identifier: GPL-3.0-or-later
// Replaying recorded pen input into the view as if drawn: for demos, bug reports and the
// latency measurement.
#pragma once

#include <QString>

#include <vector>

#include "sketch/strokes/pen_sample.h"

namespace sketch::gui {

class MainWindow;

/// Feeds the samples through the same path as live input (projection, live fit, VTK update),
/// finishing with one undoable stroke. Logs the latency to stderr.
void replay_stroke(MainWindow& window, const std::vector<PenSample>& samples);
/// Reads a stroke CSV and replays it; false (and a message on stderr) when it cannot.
bool replay_stroke_file(MainWindow& window, const QString& path);

}  // namespace sketch::gui
