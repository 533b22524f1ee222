// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/tablet/pen_fields.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

namespace sketch::tablet {

const PenReportLayout* PenFieldMap::find(std::uint8_t report_id) const {
  for (const PenReportLayout& r : reports)
    if (r.report_id == report_id) return &r;
  return nullptr;
}

std::size_t PenFieldMap::input_size(std::uint8_t report_id) const {
  for (const auto& [id, bytes] : input_sizes)
    if (id == report_id) return bytes;
  return 0;
}

namespace {

constexpr std::uint32_t kMaxValueBits = 32;

PenField* slot_for(PenReportLayout& r, Usage u) {
  switch (u) {
    case usages::x:
      return &r.x;
    case usages::y:
      return &r.y;
    case usages::tip_pressure:
      return &r.pressure;
    case usages::x_tilt:
      return &r.tilt_x;
    case usages::y_tilt:
      return &r.tilt_y;
    case usages::tip_switch:
      return &r.tip;
    case usages::in_range:
      return &r.in_range;
    case usages::barrel_switch:
      return &r.barrel;
    case usages::secondary_barrel_switch:
      return &r.secondary_barrel;
    case usages::eraser:
      return &r.eraser;
    case usages::invert:
      return &r.invert;
    default:
      return nullptr;
  }
}

bool usable(const HidField& f) {
  return f.kind == ReportKind::input && f.is_variable() && !f.is_constant() && f.bit_size > 0;
}

PenField element(const HidField& f, std::uint32_t i) {
  PenField p;
  p.bit_offset = f.bit_offset + i * f.bit_size;
  p.bit_size = f.bit_size;
  p.logical_min = f.logical_min;
  p.logical_max = f.logical_max;
  p.physical_min = f.physical_min;
  p.physical_max = f.physical_max;
  p.unit = f.unit;
  p.null_state = f.has_null_state();
  return p;
}

bool valid_value(const PenField& p) {
  return p.present() && p.bit_size <= kMaxValueBits && p.logical_max > p.logical_min;
}

DigitizerKind kind_of(const ReportDescriptor& d, int collection, Usage application) {
  for (int c = collection; c >= 0 && c < int(d.collections.size()); c = d.collections[c].parent) {
    if (d.collections[c].usage == usages::stylus) return DigitizerKind::pen;
    if (d.collections[c].usage == usages::finger) return DigitizerKind::touch;
  }
  if (application == usages::touch_screen || application == usages::touch_pad)
    return DigitizerKind::touch;
  return DigitizerKind::pen;
}

std::string range_text(const PenField& f) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "bit %u size %u logical %lld..%lld", f.bit_offset, f.bit_size,
                (long long)f.logical_min, (long long)f.logical_max);
  std::string s = buf;
  if (f.has_physical()) {
    std::snprintf(buf, sizeof buf, " phys %lld..%lld", (long long)f.physical_min,
                  (long long)f.physical_max);
    s += buf;
  }
  if (f.unit.code != 0) {
    std::snprintf(buf, sizeof buf, " unit 0x%x e%d", unsigned(f.unit.code), f.unit.exponent);
    s += buf;
  }
  return s;
}

}  // namespace

PenFieldMap build_pen_field_map(const ReportDescriptor& d) {
  PenFieldMap map;
  map.uses_report_ids = d.uses_report_ids;
  for (std::uint8_t id : d.report_ids(ReportKind::input))
    map.input_sizes.emplace_back(id, d.report_bytes(ReportKind::input, id));

  // Pass 1: per report ID, the first absolute X in a digitizer-page application collection.
  std::map<std::uint8_t, int> app_of_report;
  std::map<std::uint8_t, int> x_collection;
  for (const HidField& f : d.fields) {
    if (!usable(f) || f.is_relative() || app_of_report.count(f.report_id)) continue;
    const int app = d.application_of(f.collection);
    if (app < 0 || usage_page(d.collections[app].usage) != 0x0D) continue;
    const std::size_t n = std::min<std::size_t>(f.count, f.usages.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (f.usages[i] != usages::x) continue;
      app_of_report[f.report_id] = app;
      x_collection[f.report_id] = f.collection;
      break;
    }
  }

  // Pass 2: collect the first occurrence of every pen usage in that application.
  std::map<std::uint8_t, PenReportLayout> found;
  for (const HidField& f : d.fields) {
    auto app = app_of_report.find(f.report_id);
    if (app == app_of_report.end() || !usable(f) || !d.is_inside(f.collection, app->second))
      continue;
    PenReportLayout& r = found[f.report_id];
    const std::size_t n = std::min<std::size_t>(f.count, f.usages.size());
    for (std::size_t i = 0; i < n; ++i) {
      PenField* slot = slot_for(r, f.usages[i]);
      if (slot == nullptr || slot->present()) continue;
      if ((slot == &r.x || slot == &r.y) && f.is_relative()) continue;
      *slot = element(f, std::uint32_t(i));
    }
  }

  std::vector<std::string> problems;
  for (auto& [id, r] : found) {
    r.report_id = id;
    r.report_bytes = d.report_bytes(ReportKind::input, id);
    r.application = d.collections[app_of_report[id]].usage;
    r.kind = kind_of(d, x_collection[id], r.application);
    const std::string name = "report " + std::to_string(id);
    if (!valid_value(r.x) || !valid_value(r.y)) {
      problems.push_back(name + ": X/Y missing, wider than 32 bits or with an empty range");
      continue;
    }
    for (PenField* v : {&r.pressure, &r.tilt_x, &r.tilt_y})
      if (v->present() && !valid_value(*v)) *v = PenField{};  // unusable: treated as absent
    for (PenField* b : {&r.tip, &r.in_range, &r.barrel, &r.secondary_barrel, &r.eraser, &r.invert})
      if (b->bit_size > kMaxValueBits) *b = PenField{};
    map.reports.push_back(r);
  }
  if (map.reports.empty()) {
    std::string apps;
    for (const HidCollection& c : d.collections) {
      if (c.type != CollectionType::application || c.parent >= 0) continue;
      apps += (apps.empty() ? "" : ", ") + usage_to_string(c.usage);
    }
    std::string msg =
        "no pen collection found: no input report of a digitizer (usage page 0x0D) application "
        "collection carries Generic Desktop X and Y; application collections: " +
        (apps.empty() ? std::string("none") : apps);
    for (const std::string& p : problems)
      msg += "; " + p;
    throw NoPenCollectionError(msg);
  }
  return map;
}

std::string describe(const PenFieldMap& map) {
  std::string out;
  for (const PenReportLayout& r : map.reports) {
    out += "report " + std::to_string(r.report_id) + " (" +
           (r.kind == DigitizerKind::pen ? "pen" : "touch") + ", application " +
           usage_to_string(r.application) + ", " + std::to_string(r.report_bytes) + " bytes)\n";
    const std::pair<const char*, const PenField*> fields[] = {
        {"x", &r.x},
        {"y", &r.y},
        {"pressure", &r.pressure},
        {"tilt_x", &r.tilt_x},
        {"tilt_y", &r.tilt_y},
        {"tip", &r.tip},
        {"in_range", &r.in_range},
        {"barrel", &r.barrel},
        {"secondary_barrel", &r.secondary_barrel},
        {"eraser", &r.eraser},
        {"invert", &r.invert}};
    for (const auto& [name, f] : fields)
      if (f->present()) out += std::string("  ") + name + " " + range_text(*f) + "\n";
  }
  return out;
}

}  // namespace sketch::tablet
