// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/tablet/tablet_device.h"

namespace sketch::tablet {

std::string TabletDeviceInfo::name() const {
  if (manufacturer.empty()) return product;
  if (product.empty()) return manufacturer;
  return manufacturer + " " + product;
}

}  // namespace sketch::tablet
