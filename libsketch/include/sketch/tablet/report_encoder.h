// SPDX-License-Identifier: BSD-3-Clause
// The inverse of the decoder: builds input reports from pen states, for synthetic recordings
// and tests (encode, write .hid, read back, decode: the same values).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "sketch/tablet/pen_fields.h"
#include "sketch/tablet/tablet_report.h"

namespace sketch::tablet {

/// Writes the low `size` bits (1..64) of `value` at bit `offset`; the inverse of extract_bits.
/// Throws HidReportError if the bits run past the end of `data`.
void insert_bits(std::span<std::uint8_t> data, std::uint64_t offset, std::uint32_t size,
                 std::uint64_t value);

/// Nearest raw value whose normalised() is `t` (0..1, clamped).
std::int64_t raw_from_normalised(const PenField& f, double t);
/// Nearest raw value whose tilt_degrees() is `degrees`, within the logical range.
std::int64_t raw_from_degrees(const PenField& f, double degrees);

/// Raw values for the state's u, v, pressure and tilt (absent fields give 0).
RawPenValues quantise(const PenReportLayout& layout, const TabletReport& state);

/// A whole input report (ID byte first when the map uses IDs, `layout.report_bytes` long) with
/// `state.raw` and the switches of `state`; other bits are 0. Throws HidReportError when a raw
/// value does not fit its field's bits.
std::vector<std::uint8_t> encode_report(const PenFieldMap& map, const PenReportLayout& layout,
                                        const TabletReport& state);

}  // namespace sketch::tablet
