// SPDX-License-Identifier: GPL-3.0-or-later
// The Input menu: Qt tablet events (default) / Raw HID device… / Replay .hid file… /
// Record input… (Stop recording), with the status bar messages of TabletInput.
#pragma once

class QMainWindow;

namespace sketch::gui {

class TabletInput;

/// Adds the menu to the window's menu bar and shows the input's messages in its status bar.
void add_input_menu(QMainWindow& window, TabletInput& input);

}  // namespace sketch::gui
