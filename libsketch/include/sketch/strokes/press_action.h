// SPDX-License-Identifier: BSD-3-Clause
// What pressing does in the view: draw, erase, select, move the camera or the plane, by the
// tool chosen, what is pressed (the mouse, the pen's tip or its eraser end) and which button.
// One rule for the mouse, Qt's tablet events and raw HID pens.
#pragma once

namespace sketch {

/// The tool chosen in the toolbar. Landmark, Line and Angle place markup points; Geodesic
/// places the points a shortest path over the mesh runs through.
enum class Tool { draw, plane, select, erase, landmark, line, angle, geodesic, edit };

/// What touches the view: the mouse, the pen's tip, or the eraser end of the pen.
enum class Pointer { mouse, pen_tip, eraser_end };

/// The mouse button pressed (a pen's tip or eraser end counts as the left button).
enum class PressButton { left, middle, right };

enum class PressAction {
  none,         ///< nothing happens
  draw,         ///< a stroke begins; moving adds samples, releasing finishes it
  erase,        ///< the stroke under the pointer is erased, and every stroke it moves over
  select,       ///< the stroke (and surface point) under the pointer is selected, once
  rotate,       ///< moving rotates the camera about its focal point
  pan,          ///< moving pans the camera
  move_plane,   ///< the press goes to the plane's 3D handle
  place_point,  ///< a markup point is placed there, or the point under the pointer is dragged
};

/// The rule:
///   - the right button rotates and the middle button pans, in every tool;
///   - the eraser end erases, in every tool;
///   - otherwise (left button, pen tip) the tool decides: Draw draws, Select selects, Erase
///     erases; Landmark, Line, Angle and Geodesic place (or drag) points; Plane gives the mouse to
///     the plane's handle and ignores the pen.
PressAction press_action(Tool tool, Pointer pointer, PressButton button = PressButton::left);

}  // namespace sketch
