// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/tablet/report_encoder.h"

#include <algorithm>
#include <cmath>

#include "sketch/tablet/report_decoder.h"

namespace sketch::tablet {

void insert_bits(std::span<std::uint8_t> data, std::uint64_t offset, std::uint32_t size,
                 std::uint64_t value) {
  if (size == 0 || size > 64)
    throw HidReportError("field of " + std::to_string(size) + " bits: only 1..64 can be written");
  if (offset + size > std::uint64_t(data.size()) * 8)
    throw HidReportError("field at bit " + std::to_string(offset) + " size " +
                         std::to_string(size) + " runs past the end of a " +
                         std::to_string(data.size()) + "-byte report");
  std::uint32_t done = 0;
  std::uint64_t bit = offset;
  while (done < size) {
    const std::uint64_t byte = bit / 8;
    const std::uint32_t shift = std::uint32_t(bit % 8);
    const std::uint32_t take = std::min<std::uint32_t>(8 - shift, size - done);
    const std::uint8_t mask = std::uint8_t(((1u << take) - 1) << shift);
    const std::uint8_t chunk = std::uint8_t(((value >> done) << shift) & mask);
    data[byte] = std::uint8_t((data[byte] & ~mask) | chunk);
    done += take;
    bit += take;
  }
}

std::int64_t raw_from_normalised(const PenField& f, double t) {
  t = std::clamp(t, 0.0, 1.0);
  const double span = double(f.logical_max - f.logical_min);
  return f.logical_min + std::int64_t(std::llround(t * span));
}

std::int64_t raw_from_degrees(const PenField& f, double degrees) {
  double raw = degrees;
  if (const auto scale = f.unit.to_degrees(); scale && f.logical_max > f.logical_min) {
    const double lo = double(f.physical_lo());
    const double hi = double(f.physical_hi());
    if (hi != lo) {
      const double t = (degrees / *scale - lo) / (hi - lo);
      raw = double(f.logical_min) + t * double(f.logical_max - f.logical_min);
    }
  }
  const double clamped = std::clamp(raw, double(f.logical_min), double(f.logical_max));
  return std::int64_t(std::llround(clamped));
}

RawPenValues quantise(const PenReportLayout& l, const TabletReport& s) {
  RawPenValues raw;
  if (l.x.present()) raw.x = raw_from_normalised(l.x, s.u);
  if (l.y.present()) raw.y = raw_from_normalised(l.y, s.v);
  if (l.pressure.present()) raw.pressure = raw_from_normalised(l.pressure, s.pressure);
  if (l.tilt_x.present()) raw.tilt_x = raw_from_degrees(l.tilt_x, s.tilt_x);
  if (l.tilt_y.present()) raw.tilt_y = raw_from_degrees(l.tilt_y, s.tilt_y);
  return raw;
}

namespace {

void put(std::span<std::uint8_t> report, bool with_id, const PenField& f, std::int64_t value,
         const char* name) {
  if (!f.present()) return;
  const std::uint32_t n = f.bit_size;
  const bool fits = n >= 64 || (f.is_signed() ? value >= -(std::int64_t(1) << (n - 1)) &&
                                                    value < (std::int64_t(1) << (n - 1))
                                              : value >= 0 && value < (std::int64_t(1) << n));
  if (!fits)
    throw HidReportError(std::string(name) + " value " + std::to_string(value) +
                         " does not fit in " + std::to_string(n) + " bits");
  insert_bits(report, std::uint64_t(f.bit_offset) + (with_id ? 8 : 0), n, std::uint64_t(value));
}

/// A switch that is on: any nonzero value decodes as on, and a signed one-bit field holds only
/// 0 and -1.
void put_switch(std::span<std::uint8_t> report, bool with_id, const PenField& f, bool on,
                const char* name) {
  const std::int64_t value = !on ? 0 : (f.is_signed() && f.bit_size == 1 ? -1 : 1);
  put(report, with_id, f, value, name);
}

}  // namespace

std::vector<std::uint8_t> encode_report(const PenFieldMap& map, const PenReportLayout& l,
                                        const TabletReport& s) {
  std::vector<std::uint8_t> report(std::max<std::size_t>(l.report_bytes, 1), 0);
  const bool id = map.uses_report_ids;
  if (id) report[0] = l.report_id;
  put(report, id, l.x, s.raw.x, "X");
  put(report, id, l.y, s.raw.y, "Y");
  put(report, id, l.pressure, s.raw.pressure, "Tip Pressure");
  put(report, id, l.tilt_x, s.raw.tilt_x, "X Tilt");
  put(report, id, l.tilt_y, s.raw.tilt_y, "Y Tilt");
  put_switch(report, id, l.tip, s.tip, "Tip Switch");
  put_switch(report, id, l.in_range, s.in_range, "In Range");
  put_switch(report, id, l.barrel, s.barrel, "Barrel Switch");
  put_switch(report, id, l.secondary_barrel, s.secondary_barrel, "Secondary Barrel Switch");
  put_switch(report, id, l.eraser, s.eraser, "Eraser");
  put_switch(report, id, l.invert, s.invert, "Invert");
  return report;
}

}  // namespace sketch::tablet
