// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/tablet/hid_descriptor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <utility>

namespace sketch::tablet {

std::string usage_to_string(Usage u) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04x:%04x", unsigned(usage_page(u)), unsigned(usage_id(u)));
  return buf;
}

int HidUnit::length_power() const {
  const int nibble = int((code >> 4) & 0xF);
  return nibble >= 8 ? nibble - 16 : nibble;
}

std::optional<double> HidUnit::to_millimetres() const {
  const double scale = std::pow(10.0, exponent);
  if (is_centimetre()) return 10.0 * scale;
  if (is_inch()) return 25.4 * scale;
  return std::nullopt;
}

std::optional<double> HidUnit::to_degrees() const {
  const double scale = std::pow(10.0, exponent);
  if (is_degree()) return scale;
  if (is_radian()) return 180.0 / std::numbers::pi * scale;
  return std::nullopt;
}

Usage HidField::element_usage(std::uint32_t i) const {
  if (usages.empty()) return 0;
  return usages[std::min<std::size_t>(i, usages.size() - 1)];
}

std::vector<std::uint8_t> ReportDescriptor::report_ids(ReportKind kind) const {
  std::vector<std::uint8_t> ids;
  for (const HidField& f : fields)
    if (f.kind == kind) ids.push_back(f.report_id);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

std::size_t ReportDescriptor::report_bytes(ReportKind kind, std::uint8_t id) const {
  std::uint32_t bits = 0;
  bool found = false;
  for (const HidField& f : fields) {
    if (f.kind != kind || f.report_id != id) continue;
    found = true;
    bits = std::max(bits, f.bit_end());
  }
  if (!found) return 0;
  return (bits + 7) / 8 + (uses_report_ids ? 1 : 0);
}

int ReportDescriptor::application_of(int index) const {
  int app = -1;
  while (index >= 0 && index < int(collections.size())) {
    if (collections[index].type == CollectionType::application) app = index;
    index = collections[index].parent;
  }
  return app;
}

bool ReportDescriptor::is_inside(int index, int ancestor) const {
  while (index >= 0 && index < int(collections.size())) {
    if (index == ancestor) return true;
    index = collections[index].parent;
  }
  return false;
}

namespace {

struct Globals {
  std::uint16_t usage_page = 0;
  std::int64_t logical_min = 0;
  std::int64_t logical_max = 0;
  std::int64_t physical_min = 0;
  std::int64_t physical_max = 0;
  HidUnit unit;
  std::uint32_t report_size = 0;
  std::uint32_t report_count = 0;
  std::uint8_t report_id = 0;
};

struct UsageSpan {
  Usage first;
  Usage last;
};

struct Locals {
  std::vector<UsageSpan> spans;
  std::optional<Usage> pending_min;  ///< Usage Minimum waiting for its Usage Maximum
  std::size_t pending_min_offset = 0;
};

class Parser {
 public:
  Parser(std::span<const std::uint8_t> bytes, const DescriptorLimits& limits)
      : bytes_(bytes), limits_(limits) {}

  ReportDescriptor run() {
    if (bytes_.size() > limits_.max_descriptor_bytes)
      fail(0, "descriptor is " + std::to_string(bytes_.size()) + " bytes, more than the limit of " +
                  std::to_string(limits_.max_descriptor_bytes));
    std::size_t pos = 0;
    while (pos < bytes_.size())
      pos = item(pos);
    if (!open_.empty()) {
      fail(bytes_.size(), std::to_string(open_.size()) +
                              " collection(s) not closed: the Collection at byte " +
                              std::to_string(open_.back().second) + " has no End Collection");
    }
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(std::size_t offset, const std::string& what) const {
    throw HidDescriptorError(offset, what);
  }

  /// Parses the item at `pos` and returns the position of the next one.
  std::size_t item(std::size_t pos) {
    const std::uint8_t prefix = bytes_[pos];
    if (prefix == 0xFE) {  // long item: size byte, tag byte, data
      if (pos + 3 > bytes_.size()) fail(pos, "long item header truncated");
      const std::size_t size = bytes_[pos + 1];
      if (pos + 3 + size > bytes_.size())
        fail(pos, "long item data truncated (" + std::to_string(size) + " bytes declared, " +
                      std::to_string(bytes_.size() - pos - 3) + " left)");
      return pos + 3 + size;  // long items carry no standard meaning: skipped
    }
    const std::size_t size = (prefix & 3) == 3 ? 4 : (prefix & 3);
    if (pos + 1 + size > bytes_.size())
      fail(pos, "item 0x" + hex(prefix) + " needs " + std::to_string(size) + " data bytes, " +
                    std::to_string(bytes_.size() - pos - 1) + " left");
    std::uint32_t u = 0;
    for (std::size_t i = 0; i < size; ++i)
      u |= std::uint32_t(bytes_[pos + 1 + i]) << (8 * i);
    std::int64_t s = u;
    if (size > 0 && (u >> (8 * size - 1)) & 1)
      s = std::int64_t(u) - (std::int64_t(1) << (8 * size));
    const int type = (prefix >> 2) & 3;
    const int tag = prefix >> 4;
    switch (type) {
      case 0:
        main_item(pos, tag, u);
        break;
      case 1:
        global_item(pos, tag, size, u, s);
        break;
      case 2:
        local_item(pos, tag, size, u);
        break;
      default:
        fail(pos, "item 0x" + hex(prefix) + " has the reserved item type 3");
    }
    return pos + 1 + size;
  }

  static std::string hex(unsigned v) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%02x", v);
    return buf;
  }

  void main_item(std::size_t pos, int tag, std::uint32_t data) {
    switch (tag) {
      case 0x8:
        field(pos, ReportKind::input, data);
        break;
      case 0x9:
        field(pos, ReportKind::output, data);
        break;
      case 0xB:
        field(pos, ReportKind::feature, data);
        break;
      case 0xA:
        collection(pos, data);
        break;
      case 0xC:
        if (open_.empty()) fail(pos, "End Collection without a matching Collection");
        open_.pop_back();
        break;
      default:
        fail(pos, "unknown main item tag 0x" + hex(unsigned(tag)));
    }
    locals_ = Locals{};
  }

  void collection(std::size_t pos, std::uint32_t data) {
    if (int(open_.size()) >= limits_.max_collection_depth)
      fail(pos, "collections nested deeper than " + std::to_string(limits_.max_collection_depth));
    if (out_.collections.size() >= limits_.max_collections)
      fail(pos, "more than " + std::to_string(limits_.max_collections) + " collections");
    if (data > 0xFF) fail(pos, "collection type " + std::to_string(data) + " out of range");
    HidCollection c;
    c.type = CollectionType(data);
    c.usage = locals_.spans.empty() ? (locals_.pending_min ? *locals_.pending_min : 0)
                                    : locals_.spans.front().first;
    c.parent = open_.empty() ? -1 : open_.back().first;
    c.depth = int(open_.size());
    open_.emplace_back(int(out_.collections.size()), pos);
    out_.collections.push_back(c);
  }

  void field(std::size_t pos, ReportKind kind, std::uint32_t flags) {
    const Globals& g = globals_;
    if (g.report_size > limits_.max_report_size_bits)
      fail(pos, "Report Size " + std::to_string(g.report_size) +
                    " bits is more than the limit of " +
                    std::to_string(limits_.max_report_size_bits));
    if (g.report_count > limits_.max_report_count)
      fail(pos, "Report Count " + std::to_string(g.report_count) + " is more than the limit of " +
                    std::to_string(limits_.max_report_count));
    if (out_.fields.size() >= limits_.max_fields)
      fail(pos, "more than " + std::to_string(limits_.max_fields) + " main items");
    if (out_.uses_report_ids && g.report_id == 0)
      fail(pos, "main item without a Report ID in a descriptor that uses report IDs");
    std::uint32_t& offset = offsets_[{int(kind), g.report_id}];
    const std::uint64_t end = std::uint64_t(offset) + std::uint64_t(g.report_size) * g.report_count;
    if (end > limits_.max_report_bits)
      fail(pos, "report " + std::to_string(g.report_id) + " grows to " + std::to_string(end) +
                    " bits, more than the limit of " + std::to_string(limits_.max_report_bits));
    if (locals_.pending_min) locals_.spans.push_back({*locals_.pending_min, *locals_.pending_min});
    HidField f;
    f.kind = kind;
    f.report_id = g.report_id;
    f.bit_offset = offset;
    f.bit_size = g.report_size;
    f.count = g.report_count;
    f.flags = flags;
    f.logical_min = g.logical_min;
    f.logical_max = g.logical_max;
    f.physical_min = g.physical_min;
    f.physical_max = g.physical_max;
    f.unit = g.unit;
    f.collection = open_.empty() ? -1 : open_.back().first;
    // Variable items need one usage per element; arrays list every selectable usage.
    const std::size_t wanted =
        f.is_variable() ? g.report_count : std::size_t(limits_.max_report_count);
    for (const UsageSpan& span : locals_.spans) {
      for (std::uint64_t u = span.first; u <= span.last && f.usages.size() < wanted; ++u)
        f.usages.push_back(Usage(u));
      if (f.usages.size() >= wanted) break;
    }
    total_usages_ += f.usages.size();
    if (total_usages_ > limits_.max_total_usages)
      fail(pos, "more than " + std::to_string(limits_.max_total_usages) + " usages in all");
    offset = std::uint32_t(end);
    out_.fields.push_back(std::move(f));
  }

  void global_item(std::size_t pos, int tag, std::size_t size, std::uint32_t u, std::int64_t s) {
    Globals& g = globals_;
    switch (tag) {
      case 0x0:
        if (u > 0xFFFF) fail(pos, "Usage Page 0x" + hex(u) + " is wider than 16 bits");
        g.usage_page = std::uint16_t(u);
        break;
      case 0x1:
        g.logical_min = s;
        break;
      // A maximum that reads negative while its minimum is not is an unsigned value (common
      // in real descriptors, e.g. 26 ff ff for 0..65535); the Linux HID core reads it so too.
      case 0x2:
        g.logical_max = g.logical_min >= 0 ? std::int64_t(u) : s;
        break;
      case 0x3:
        g.physical_min = s;
        break;
      case 0x4:
        g.physical_max = g.physical_min >= 0 ? std::int64_t(u) : s;
        break;
      case 0x5:
        // The spec encodes the exponent as a 4-bit two's-complement nibble (0x0D = -3); some
        // devices write a whole signed byte instead (0xFD = -3). Accept both.
        if (u <= 0xF)
          g.unit.exponent = u >= 8 ? int(u) - 16 : int(u);
        else
          g.unit.exponent = int(std::clamp<std::int64_t>(s, -1000, 1000));
        break;
      case 0x6:
        g.unit.code = u;
        break;
      case 0x7:
        g.report_size = u;
        break;
      case 0x8:
        if (u == 0 || u > 0xFF) fail(pos, "Report ID " + std::to_string(u) + " is not 1..255");
        if (!out_.uses_report_ids && !out_.fields.empty())
          fail(pos, "Report ID after main items that had no report ID");
        out_.uses_report_ids = true;
        g.report_id = std::uint8_t(u);
        break;
      case 0x9:
        g.report_count = u;
        break;
      case 0xA:
        if (int(stack_.size()) >= limits_.max_push_depth)
          fail(pos, "Push nested deeper than " + std::to_string(limits_.max_push_depth));
        stack_.push_back(g);
        break;
      case 0xB:
        if (stack_.empty()) fail(pos, "Pop without a matching Push");
        g = stack_.back();
        stack_.pop_back();
        break;
      default:
        fail(pos, "unknown global item tag 0x" + hex(unsigned(tag)));
    }
    (void)size;
  }

  Usage extend(std::size_t size, std::uint32_t u) const {
    return size == 4 ? Usage(u) : make_usage(globals_.usage_page, std::uint16_t(u));
  }

  void local_item(std::size_t pos, int tag, std::size_t size, std::uint32_t u) {
    switch (tag) {
      case 0x0: {
        const Usage usage = extend(size, u);
        locals_.spans.push_back({usage, usage});
        break;
      }
      case 0x1:
        if (locals_.pending_min)
          locals_.spans.push_back({*locals_.pending_min, *locals_.pending_min});
        locals_.pending_min = extend(size, u);
        locals_.pending_min_offset = pos;
        break;
      case 0x2: {
        if (!locals_.pending_min) fail(pos, "Usage Maximum without a Usage Minimum");
        const Usage first = *locals_.pending_min;
        // A short Usage Maximum takes its page from the minimum (they must share one).
        const Usage last = size == 4 ? Usage(u) : make_usage(usage_page(first), std::uint16_t(u));
        if (usage_page(first) != usage_page(last))
          fail(pos, "Usage Minimum and Maximum are on different usage pages");
        if (last < first)
          fail(pos, "Usage Maximum " + usage_to_string(last) + " is below the Usage Minimum " +
                        usage_to_string(first));
        locals_.spans.push_back({first, last});
        locals_.pending_min.reset();
        break;
      }
      default:
        break;  // designators, strings and delimiters: no effect on the report layout
    }
  }

  std::span<const std::uint8_t> bytes_;
  DescriptorLimits limits_;
  ReportDescriptor out_;
  Globals globals_;
  Locals locals_;
  std::vector<Globals> stack_;
  std::vector<std::pair<int, std::size_t>> open_;  ///< open collections: index, byte offset
  std::map<std::pair<int, int>, std::uint32_t> offsets_;
  std::size_t total_usages_ = 0;
};

}  // namespace

ReportDescriptor parse_report_descriptor(std::span<const std::uint8_t> bytes,
                                         const DescriptorLimits& limits) {
  return Parser(bytes, limits).run();
}

}  // namespace sketch::tablet
