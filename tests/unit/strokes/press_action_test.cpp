// SPDX-License-Identifier: BSD-3-Clause
// What a press does in the view (press_action): one table for the mouse, the pen's tip and its
// eraser end, in every tool.
#include <gtest/gtest.h>

#include "sketch/strokes/press_action.h"

namespace sketch {
namespace {

constexpr Tool kTools[] = {Tool::draw, Tool::plane, Tool::select,   Tool::erase, Tool::landmark,
                           Tool::line, Tool::angle, Tool::geodesic, Tool::edit};

TEST(PressAction, TheMouseLeftButtonDoesWhatTheToolSays) {
  EXPECT_EQ(press_action(Tool::draw, Pointer::mouse, PressButton::left), PressAction::draw);
  EXPECT_EQ(press_action(Tool::select, Pointer::mouse, PressButton::left), PressAction::select);
  EXPECT_EQ(press_action(Tool::erase, Pointer::mouse, PressButton::left), PressAction::erase);
  EXPECT_EQ(press_action(Tool::plane, Pointer::mouse, PressButton::left), PressAction::move_plane);
  for (const Tool t : {Tool::landmark, Tool::line, Tool::angle, Tool::geodesic, Tool::edit})
    EXPECT_EQ(press_action(t, Pointer::mouse, PressButton::left), PressAction::place_point);
}

TEST(PressAction, RightRotatesAndMiddlePansInEveryTool) {
  for (const Tool tool : kTools)
    for (const Pointer pointer : {Pointer::mouse, Pointer::pen_tip, Pointer::eraser_end}) {
      EXPECT_EQ(press_action(tool, pointer, PressButton::right), PressAction::rotate);
      EXPECT_EQ(press_action(tool, pointer, PressButton::middle), PressAction::pan);
    }
}

TEST(PressAction, ThePenTipDoesWhatTheToolSaysButLeavesThePlaneHandleAlone) {
  EXPECT_EQ(press_action(Tool::draw, Pointer::pen_tip), PressAction::draw);
  EXPECT_EQ(press_action(Tool::select, Pointer::pen_tip), PressAction::select);
  EXPECT_EQ(press_action(Tool::erase, Pointer::pen_tip), PressAction::erase);
  EXPECT_EQ(press_action(Tool::plane, Pointer::pen_tip), PressAction::none);
  EXPECT_EQ(press_action(Tool::landmark, Pointer::pen_tip), PressAction::place_point);
}

TEST(PressAction, TheEraserEndErasesInEveryTool) {
  for (const Tool tool : kTools)
    EXPECT_EQ(press_action(tool, Pointer::eraser_end), PressAction::erase);
}

TEST(PressAction, TheMouseAndThePenTipAgreeWhereverBothCanPress) {
  for (const Tool tool : kTools) {
    if (tool == Tool::plane) continue;  // the handle takes the mouse only
    EXPECT_EQ(press_action(tool, Pointer::mouse), press_action(tool, Pointer::pen_tip));
  }
}

}  // namespace
}  // namespace sketch
