// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/tablet/report_decoder.h"

#include <algorithm>
#include <cmath>

namespace sketch::tablet {

std::uint64_t extract_bits(std::span<const std::uint8_t> data, std::uint64_t offset,
                           std::uint32_t size) {
  if (size == 0 || size > 64)
    throw HidReportError("field of " + std::to_string(size) + " bits: only 1..64 can be read");
  const std::uint64_t end = offset + size;
  if (end > std::uint64_t(data.size()) * 8)
    throw HidReportError("field at bit " + std::to_string(offset) + " size " +
                         std::to_string(size) + " runs past the end of a " +
                         std::to_string(data.size()) + "-byte report");
  std::uint64_t value = 0;
  std::uint32_t got = 0;
  std::uint64_t bit = offset;
  while (got < size) {
    const std::uint64_t byte = bit / 8;
    const std::uint32_t shift = std::uint32_t(bit % 8);
    const std::uint32_t take = std::min<std::uint32_t>(8 - shift, size - got);
    const std::uint64_t chunk = (std::uint64_t(data[byte]) >> shift) & ((1u << take) - 1);
    value |= chunk << got;
    got += take;
    bit += take;
  }
  return value;
}

std::int64_t field_value(std::span<const std::uint8_t> report, bool with_id, const PenField& f) {
  const std::uint64_t offset = std::uint64_t(f.bit_offset) + (with_id ? 8 : 0);
  const std::uint64_t raw = extract_bits(report, offset, f.bit_size);
  if (f.is_signed() && f.bit_size < 64 && (raw >> (f.bit_size - 1)) & 1)
    return std::int64_t(raw) - (std::int64_t(1) << f.bit_size);
  return std::int64_t(raw);
}

double normalised(const PenField& f, std::int64_t value) {
  if (f.logical_max <= f.logical_min) return 0;
  const double t = double(value - f.logical_min) / double(f.logical_max - f.logical_min);
  return std::clamp(t, 0.0, 1.0);
}

double tilt_degrees(const PenField& f, std::int64_t value) {
  double degrees = double(value);
  if (const auto scale = f.unit.to_degrees(); scale && f.logical_max > f.logical_min) {
    const double t = double(value - f.logical_min) / double(f.logical_max - f.logical_min);
    const double lo = double(f.physical_lo());
    const double hi = double(f.physical_hi());
    degrees = (lo + t * (hi - lo)) * *scale;
  }
  // A descriptor's physical range and unit exponent can make that infinite times zero.
  if (std::isnan(degrees)) return 0.0;
  return std::clamp(degrees, -90.0, 90.0);
}

std::optional<TabletReport> ReportDecoder::decode(std::span<const std::uint8_t> report,
                                                  double time) const {
  if (report.empty()) throw HidReportError("empty input report");
  const std::uint8_t id = map_.uses_report_ids ? report[0] : 0;
  const std::size_t declared = map_.input_size(id);
  if (declared == 0)
    throw HidReportError("input report ID " + std::to_string(id) +
                         " is not declared by the report descriptor");
  if (report.size() < declared)
    throw HidReportError("input report ID " + std::to_string(id) + " is " +
                         std::to_string(report.size()) + " bytes, the descriptor declares " +
                         std::to_string(declared));
  const PenReportLayout* layout = map_.find(id);
  if (layout == nullptr) return std::nullopt;

  const bool with_id = map_.uses_report_ids;
  auto value = [&](const PenField& f) -> std::int64_t {
    return f.present() ? field_value(report, with_id, f) : 0;
  };
  auto flag = [&](const PenField& f) { return f.present() && value(f) != 0; };

  TabletReport r;
  r.report_id = id;
  r.kind = layout->kind;
  r.time = time;
  r.raw.x = value(layout->x);
  r.raw.y = value(layout->y);
  r.raw.pressure = value(layout->pressure);
  r.raw.tilt_x = value(layout->tilt_x);
  r.raw.tilt_y = value(layout->tilt_y);
  r.tip = flag(layout->tip);
  r.in_range = layout->in_range.present() ? flag(layout->in_range) : r.tip;
  r.barrel = flag(layout->barrel);
  r.secondary_barrel = flag(layout->secondary_barrel);
  r.eraser = flag(layout->eraser);
  r.invert = flag(layout->invert);
  r.u = normalised(layout->x, r.raw.x);
  r.v = normalised(layout->y, r.raw.y);
  r.pressure = layout->pressure.present() ? normalised(layout->pressure, r.raw.pressure)
                                          : (r.tip ? 1.0 : 0.0);
  r.tilt_x = layout->tilt_x.present() ? tilt_degrees(layout->tilt_x, r.raw.tilt_x) : 0.0;
  r.tilt_y = layout->tilt_y.present() ? tilt_degrees(layout->tilt_y, r.raw.tilt_y) : 0.0;
  return r;
}

}  // namespace sketch::tablet
