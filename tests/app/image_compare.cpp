// SPDX-License-Identifier: GPL-3.0-or-later
#include "image_compare.h"

#include <algorithm>
#include <cstdlib>

namespace sketch::testing {

ImageDifference compare_images(const QImage& actual, const QImage& expected,
                               int channel_tolerance) {
  ImageDifference d;
  if (actual.isNull() || expected.isNull() || actual.size() != expected.size()) return d;
  const QImage a = actual.convertToFormat(QImage::Format_RGB32);
  const QImage e = expected.convertToFormat(QImage::Format_RGB32);
  long changed = 0;
  d.max_channel_difference = 0;
  for (int y = 0; y < a.height(); ++y) {
    const auto* pa = reinterpret_cast<const QRgb*>(a.constScanLine(y));
    const auto* pe = reinterpret_cast<const QRgb*>(e.constScanLine(y));
    for (int x = 0; x < a.width(); ++x) {
      const int diff =
          std::max({std::abs(qRed(pa[x]) - qRed(pe[x])), std::abs(qGreen(pa[x]) - qGreen(pe[x])),
                    std::abs(qBlue(pa[x]) - qBlue(pe[x]))});
      d.max_channel_difference = std::max(d.max_channel_difference, diff);
      if (diff > channel_tolerance) ++changed;
    }
  }
  d.comparable = true;
  d.changed_fraction = static_cast<double>(changed) / (static_cast<double>(a.width()) * a.height());
  return d;
}

}  // namespace sketch::testing
