// SPDX-License-Identifier: BSD-3-Clause
// Bit-exact extraction of pen values from input reports, with the field map of a descriptor.
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "sketch/tablet/pen_fields.h"
#include "sketch/tablet/tablet_report.h"

namespace sketch::tablet {

/// `size` bits (1..64) starting at bit `offset` of `data`, HID bit order (little-endian bytes,
/// least significant bit first). Throws HidReportError if the bits run past the end of `data`.
std::uint64_t extract_bits(std::span<const std::uint8_t> data, std::uint64_t offset,
                           std::uint32_t size);

/// The field's value in `report` (whole report, including its ID byte when `with_id`), sign
/// extended when the field is signed.
std::int64_t field_value(std::span<const std::uint8_t> report, bool with_id, const PenField& f);

/// Normalisation rules (docs/tablet.md):
/// - u, v, pressure: (value − logical min) / (logical max − logical min), clamped to 0..1.
/// - tilt: when the field's unit is an angle (0x14 degrees, 0x12 radians) the logical value is
///   mapped linearly onto the physical range and converted to degrees; otherwise (no unit, or a
///   unit that is not an angle, e.g. physical globals inherited from X) the logical value is
///   taken as degrees, which is what Huion, XP-Pen and UGEE firmwares send in −127..127 fields.
///   Either way the result is clamped to −90..90.
double normalised(const PenField& f, std::int64_t value);
double tilt_degrees(const PenField& f, std::int64_t value);

class ReportDecoder {
 public:
  explicit ReportDecoder(PenFieldMap map) : map_(std::move(map)) {}

  /// Decodes one input report as hid_read returns it (report ID first when the descriptor uses
  /// IDs). Returns nothing for a report the descriptor declares but that is not a pen/touch
  /// report. Throws HidReportError for an empty report, a report ID the descriptor does not
  /// declare, or a report shorter than the descriptor says.
  std::optional<TabletReport> decode(std::span<const std::uint8_t> report, double time) const;

  const PenFieldMap& map() const { return map_; }

 private:
  PenFieldMap map_;
};

}  // namespace sketch::tablet
