// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/strokes/press_action.h"

namespace sketch {

PressAction press_action(Tool tool, Pointer pointer, PressButton button) {
  if (button == PressButton::right) return PressAction::rotate;
  if (button == PressButton::middle) return PressAction::pan;
  if (pointer == Pointer::eraser_end) return PressAction::erase;
  switch (tool) {
    case Tool::draw:
      return PressAction::draw;
    case Tool::select:
      return PressAction::select;
    case Tool::erase:
      return PressAction::erase;
    case Tool::landmark:
    case Tool::line:
    case Tool::angle:
    case Tool::geodesic:
    case Tool::edit:  // a knot grabbed and dragged
      return PressAction::place_point;
    case Tool::plane:
      return pointer == Pointer::mouse ? PressAction::move_plane : PressAction::none;
  }
  return PressAction::none;
}

}  // namespace sketch
