// SPDX-License-Identifier: BSD-3-Clause
// Where the pen values live in a device's input reports: the field map of the digitizer
// collections (usage page 0x0D) that carry Generic Desktop X and Y.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sketch/tablet/hid_descriptor.h"

namespace sketch::tablet {

namespace usages {
constexpr Usage x = make_usage(0x01, 0x30);
constexpr Usage y = make_usage(0x01, 0x31);
constexpr Usage digitizer = make_usage(0x0D, 0x01);
constexpr Usage pen = make_usage(0x0D, 0x02);
constexpr Usage touch_screen = make_usage(0x0D, 0x04);
constexpr Usage touch_pad = make_usage(0x0D, 0x05);
constexpr Usage stylus = make_usage(0x0D, 0x20);
constexpr Usage finger = make_usage(0x0D, 0x22);
constexpr Usage tip_pressure = make_usage(0x0D, 0x30);
constexpr Usage in_range = make_usage(0x0D, 0x32);
constexpr Usage invert = make_usage(0x0D, 0x3C);
constexpr Usage x_tilt = make_usage(0x0D, 0x3D);
constexpr Usage y_tilt = make_usage(0x0D, 0x3E);
constexpr Usage tip_switch = make_usage(0x0D, 0x42);
constexpr Usage barrel_switch = make_usage(0x0D, 0x44);
constexpr Usage eraser = make_usage(0x0D, 0x45);
constexpr Usage secondary_barrel_switch = make_usage(0x0D, 0x5A);
}  // namespace usages

/// One value inside a report: `bit_size` bits at `bit_offset`, counted from the first bit after
/// the report ID byte (the convention of hid-tools and tests/data/hid/SOURCES.md).
struct PenField {
  std::uint32_t bit_offset = 0;
  std::uint32_t bit_size = 0;  ///< 0: the report has no such field
  std::int64_t logical_min = 0;
  std::int64_t logical_max = 0;
  std::int64_t physical_min = 0;
  std::int64_t physical_max = 0;
  HidUnit unit;
  bool null_state = false;

  bool present() const { return bit_size > 0; }
  /// Values are two's complement when the logical minimum is negative (HID 1.11, 5.8).
  bool is_signed() const { return logical_min < 0; }
  /// Physical range as declared, or the logical range when both physical limits are 0.
  std::int64_t physical_lo() const { return has_physical() ? physical_min : logical_min; }
  std::int64_t physical_hi() const { return has_physical() ? physical_max : logical_max; }
  bool has_physical() const { return physical_min != 0 || physical_max != 0; }
};

enum class DigitizerKind : std::uint8_t { pen, touch };

/// One input report of a digitizer collection that carries X and Y. When a usage occurs more
/// than once in the report (a repeated last usage, or several touch contacts) the first
/// occurrence is used.
struct PenReportLayout {
  std::uint8_t report_id = 0;
  std::size_t report_bytes = 0;  ///< including the report ID byte when IDs are used
  Usage application = 0;         ///< usage of the top-level application collection
  DigitizerKind kind = DigitizerKind::pen;
  PenField x, y, pressure, tilt_x, tilt_y;
  PenField tip, in_range, barrel, secondary_barrel, eraser, invert;
};

struct PenFieldMap {
  bool uses_report_ids = false;
  std::vector<PenReportLayout> reports;  ///< ascending report ID
  /// Declared sizes (bytes, including the ID byte) of every input report, for checking lengths.
  std::vector<std::pair<std::uint8_t, std::size_t>> input_sizes;

  const PenReportLayout* find(std::uint8_t report_id) const;
  /// Declared input report size for `report_id`, 0 if the descriptor declares none.
  std::size_t input_size(std::uint8_t report_id) const;
};

/// Builds the map. Throws NoPenCollectionError ("no pen collection found: ...", naming the
/// application collections the descriptor does declare) when no report qualifies.
PenFieldMap build_pen_field_map(const ReportDescriptor& descriptor);

/// Human-readable summary (one line per report and field), for `hid list` and errors.
std::string describe(const PenFieldMap& map);

}  // namespace sketch::tablet
