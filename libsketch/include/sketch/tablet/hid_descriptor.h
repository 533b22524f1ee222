// SPDX-License-Identifier: BSD-3-Clause
// HID report descriptors (Device Class Definition for HID 1.11, section 6.2.2): the item stream
// parsed into collections and report fields, with every global and local item resolved.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sketch/tablet/hid_error.h"

namespace sketch::tablet {

/// An extended usage: usage page in the high 16 bits, usage ID in the low 16 bits.
using Usage = std::uint32_t;
constexpr Usage make_usage(std::uint16_t page, std::uint16_t id) {
  return (Usage(page) << 16) | id;
}
constexpr std::uint16_t usage_page(Usage u) {
  return std::uint16_t(u >> 16);
}
constexpr std::uint16_t usage_id(Usage u) {
  return std::uint16_t(u & 0xFFFF);
}

/// "pppp:iiii" in hex, as hid-tools and SOURCES.md print usages.
std::string usage_to_string(Usage u);

enum class ReportKind : std::uint8_t { input, output, feature };

enum class CollectionType : std::uint8_t {
  physical = 0,
  application = 1,
  logical = 2,
  report = 3,
  named_array = 4,
  usage_switch = 5,
  usage_modifier = 6,
};

/// The Unit global item: nibble 0 is the system (1 SI linear, 2 SI rotation, 3 English linear,
/// 4 English rotation), nibbles 1-6 the exponents of length, mass, time, temperature, current,
/// luminous intensity. `exponent` is the Unit Exponent (a power of ten).
struct HidUnit {
  std::uint32_t code = 0;
  int exponent = 0;

  std::uint8_t system() const { return code & 0xF; }
  /// Signed 4-bit exponent of the length (or, for rotation systems, angle) dimension.
  int length_power() const;
  /// Only the length/angle nibble may be set, with power 1, and the rest 0.
  bool is_pure_length() const { return (code & ~0xFFu) == 0 && length_power() == 1; }
  bool is_centimetre() const { return system() == 1 && is_pure_length(); }
  bool is_inch() const { return system() == 3 && is_pure_length(); }
  bool is_radian() const { return system() == 2 && is_pure_length(); }
  bool is_degree() const { return system() == 4 && is_pure_length(); }
  /// Multiplier from a physical value with this unit to millimetres, if it is a length.
  std::optional<double> to_millimetres() const;
  /// Multiplier from a physical value with this unit to degrees, if it is an angle.
  std::optional<double> to_degrees() const;
  bool operator==(const HidUnit&) const = default;
};

struct HidCollection {
  CollectionType type = CollectionType::physical;
  Usage usage = 0;
  int parent = -1;  ///< index into ReportDescriptor::collections, -1 for top level
  int depth = 0;    ///< 0 for top level
};

/// Main-item flag bits (Input, Output and Feature items).
namespace field_flags {
constexpr std::uint32_t constant = 1u << 0;
constexpr std::uint32_t variable = 1u << 1;
constexpr std::uint32_t relative = 1u << 2;
constexpr std::uint32_t null_state = 1u << 6;
}  // namespace field_flags

/// One Input, Output or Feature main item: `count` elements of `bit_size` bits.
struct HidField {
  ReportKind kind = ReportKind::input;
  std::uint8_t report_id = 0;    ///< 0 when the descriptor declares no report IDs
  std::uint32_t bit_offset = 0;  ///< from the first bit after the report ID byte (if any)
  std::uint32_t bit_size = 0;    ///< Report Size
  std::uint32_t count = 0;       ///< Report Count
  std::uint32_t flags = 0;       ///< field_flags bits
  /// Variable items: the usage of each element, at most `count` of them (element_usage()
  /// repeats the last one for the remaining elements). Array items: the usages the array can
  /// select, in declaration order (usage ranges expanded).
  std::vector<Usage> usages;
  std::int64_t logical_min = 0;
  std::int64_t logical_max = 0;
  std::int64_t physical_min = 0;  ///< as declared; both 0 means "same as logical"
  std::int64_t physical_max = 0;
  HidUnit unit;
  int collection = -1;  ///< innermost enclosing collection, -1 when none

  bool is_constant() const { return flags & field_flags::constant; }
  bool is_variable() const { return flags & field_flags::variable; }
  bool is_relative() const { return flags & field_flags::relative; }
  bool has_null_state() const { return flags & field_flags::null_state; }
  /// Usage of element `i` of a variable item (0 if the item has no usages).
  Usage element_usage(std::uint32_t i) const;
  std::uint32_t bit_end() const { return bit_offset + bit_size * count; }
};

/// Limits that keep hostile descriptors from costing unbounded memory or time.
struct DescriptorLimits {
  std::size_t max_descriptor_bytes = 65536;
  std::uint32_t max_report_size_bits = 256;   ///< per element (Linux's limit too)
  std::uint32_t max_report_count = 12288;     ///< per main item (Linux's HID_MAX_USAGES)
  std::uint32_t max_report_bits = 16384 * 8;  ///< per report (Linux's HID_MAX_BUFFER_SIZE)
  int max_collection_depth = 64;
  int max_push_depth = 16;
  std::size_t max_fields = 65536;
  std::size_t max_collections = 65536;
  std::size_t max_total_usages = 1u << 20;  ///< usages stored over all fields
};

class ReportDescriptor {
 public:
  std::vector<HidCollection> collections;
  std::vector<HidField> fields;
  bool uses_report_ids = false;

  /// Report IDs of the given kind that have at least one field, ascending (0 when the
  /// descriptor declares no report IDs).
  std::vector<std::uint8_t> report_ids(ReportKind kind) const;
  /// Size of the report in bytes, including the report ID byte when IDs are used; 0 when the
  /// descriptor declares no such report.
  std::size_t report_bytes(ReportKind kind, std::uint8_t id) const;
  /// The top-level application collection that contains collection `index` (-1 if none).
  int application_of(int index) const;
  /// Whether collection `index` is `ancestor` or lies inside it.
  bool is_inside(int index, int ancestor) const;
};

/// Parses a report descriptor. Throws HidDescriptorError (with the byte offset) on truncated
/// items, unbalanced collections, Push/Pop misuse, report ID 0, sizes or counts beyond `limits`.
ReportDescriptor parse_report_descriptor(std::span<const std::uint8_t> bytes,
                                         const DescriptorLimits& limits = {});

}  // namespace sketch::tablet
