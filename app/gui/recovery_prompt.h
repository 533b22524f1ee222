// SPDX-License-Identifier: GPL-3.0-or-later
// The question asked at start-up for each orphaned autosave: restore it, discard it, or keep
// it for later (the safe answer, also what Escape gives).
#pragma once

class QWidget;

namespace sketch::gui {

class RecoverySlot;

enum class RecoveryChoice { restore, discard, later };

/// "sketch3d did not close normally. Restore the autosaved sketch of /path/x.sketch.json?",
/// with the autosave's time, and a note when the document was saved after it.
RecoveryChoice ask_recovery(QWidget* parent, const RecoverySlot& slot);

}  // namespace sketch::gui
