// SPDX-License-Identifier: GPL-3.0-or-later
// Image regression: compare a rendered view with a baseline PNG.
#pragma once

#include <QImage>
#include <QString>

namespace sketch::testing {

struct ImageDifference {
  bool comparable = false;      ///< same size, both loaded
  double changed_fraction = 1;  ///< pixels whose largest channel difference exceeds the tolerance
  int max_channel_difference = 255;
};

/// `channel_tolerance`: a pixel counts as changed when one of its RGB channels differs by more
/// than this (0-255). Anti-aliasing and driver rounding move channels by a few units; a moved or
/// missing object changes whole regions.
ImageDifference compare_images(const QImage& actual, const QImage& expected, int channel_tolerance);

}  // namespace sketch::testing
