// SPDX-License-Identifier: GPL-3.0-or-later
// sketch3d-cli hid list [--all]
// sketch3d-cli hid replay FILE.hid [--viewport W H] [--out samples.csv] [--rotation 0|90|180|270]
//                         [--stretch] [--area "u0 v0 u1 v1"] [--pressure-gamma G]
// sketch3d-cli hid record --device PATH --seconds N --out FILE.hid
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "common/hidapi_device.h"
#include "sketch/tablet/area_mapping.h"
#include "sketch/tablet/hid_recording.h"
#include "sketch/tablet/pen_fields.h"
#include "sketch/tablet/recording_header.h"
#include "sketch/tablet/recording_player.h"

namespace sketch::cli {

namespace {

using namespace sketch::tablet;

int run_list(const std::vector<std::string>& argv) {
  const Arguments args(argv, {}, {"all"});
  if (!args.positional().empty()) throw UsageError("unexpected argument " + args.positional()[0]);
  const auto devices = app::enumerate_hid_devices(!args.flag("all"));
  if (devices.empty()) {
    std::fprintf(stderr, "hid list: no %s found%s\n",
                 args.flag("all") ? "HID devices" : "digitizers (usage page 0x0D)",
                 args.flag("all") ? "" : "; --all lists every HID device");
    return 0;
  }
  for (const TabletDeviceInfo& d : devices) {
    std::printf("%s  %04x:%04x  usage %04x:%04x  interface %d  %s\n", d.path.c_str(),
                unsigned(d.vendor_id), unsigned(d.product_id), unsigned(d.usage_page),
                unsigned(d.usage), d.interface_number, d.name().c_str());
    try {
      const PenFieldMap map =
          build_pen_field_map(parse_report_descriptor(app::read_hidraw_descriptor(d.path)));
      std::istringstream lines(describe(map));
      for (std::string line; std::getline(lines, line);)
        std::printf("    %s\n", line.c_str());
    } catch (const TabletError& e) {
      std::printf("    (%s)\n", e.what());
    }
  }
  return 0;
}

/// Pulls "--viewport W H" out of the arguments (Arguments takes one value per option).
std::optional<std::pair<double, double>> take_viewport(std::vector<std::string>& argv) {
  std::optional<std::pair<double, double>> viewport;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    if (argv[i] != "--viewport") continue;
    if (viewport) throw UsageError("option --viewport given more than once");
    if (i + 2 >= argv.size()) throw UsageError("option --viewport needs two values: W H");
    const double w = parse_number(argv[i + 1], "viewport width");
    const double h = parse_number(argv[i + 2], "viewport height");
    if (!(w > 0) || !(h > 0)) throw UsageError("viewport width and height must be positive");
    viewport = {w, h};
    argv.erase(argv.begin() + i, argv.begin() + i + 3);
    --i;
  }
  return viewport;
}

TabletArea parse_area(const std::string& text) {
  std::istringstream in(text);
  TabletArea a;
  std::string u0, v0, u1, v1, extra;
  if (!(in >> u0 >> v0 >> u1 >> v1) || (in >> extra))
    throw UsageError("--area needs four numbers \"u0 v0 u1 v1\"");
  a.u0 = parse_number(u0, "area u0");
  a.v0 = parse_number(v0, "area v0");
  a.u1 = parse_number(u1, "area u1");
  a.v1 = parse_number(v1, "area v1");
  return a;
}

/// "FILE:LINE: what" for problems found after reading (the descriptor, an event).
UsageError file_error(const std::string& file, std::size_t line, const std::string& what) {
  return UsageError(file + ":" + std::to_string(line) + ": " + what);
}

int run_replay(std::vector<std::string> argv) {
  const auto viewport = take_viewport(argv);
  const Arguments args(argv, {"out", "rotation", "area", "pressure-gamma"}, {"stretch"});
  if (args.positional().size() != 1) throw UsageError("hid replay needs one FILE.hid");
  const std::string path = args.positional()[0];

  AreaMappingSettings settings;
  if (auto r = args.value("rotation")) {
    try {
      settings.rotation = rotation_from_degrees(int(parse_number(*r, "rotation")));
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
  if (auto a = args.value("area")) settings.area = parse_area(*a);
  settings.preserve_aspect = !args.flag("stretch");
  PressureCurve curve;
  if (auto g = args.value("pressure-gamma")) {
    try {
      curve = PressureCurve::gamma(parse_number(*g, "pressure gamma"));
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }

  HidRecording rec;
  try {
    rec = read_hid_recording_file(path);
  } catch (const HidRecordingError& e) {
    throw UsageError(e.what());
  }
  const std::size_t descriptor_line = rec.descriptor_line, events = rec.events.size();
  std::optional<RecordingPlayer> player;
  try {
    player.emplace(std::move(rec), RecordingPlayer::BadReports::fail);
  } catch (const TabletError& e) {
    throw file_error(path, descriptor_line, e.what());
  }
  const PenFieldMap& map = player->map();
  std::map<std::uint8_t, AreaMapping> mappings;
  if (viewport) {
    settings.target = {0, 0, viewport->first, viewport->second};
    for (const PenReportLayout& l : map.reports) {
      AreaMappingSettings s = settings;
      s.tablet_aspect = tablet_aspect(l);
      try {
        mappings.emplace(l.report_id, AreaMapping(s));
      } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
      }
    }
  }

  std::ofstream file;
  std::ostream* out = &std::cout;
  if (auto o = args.value("out")) {
    file.open(*o);
    if (!file) throw UsageError(*o + ": cannot write file");
    out = &file;
  }
  *out << "time,u,v,pressure,tilt_x,tilt_y,in_range,tip,eraser,barrel" << (viewport ? ",x,y" : "")
       << '\n';
  std::size_t rows = 0;
  char line[320];
  while (!player->done()) {
    std::optional<TabletReport> r;
    try {
      r = player->play_next();
    } catch (const HidReportError& err) {
      throw file_error(path, player->recording().events[player->played() - 1].line, err.what());
    }
    if (!r) continue;
    int n = std::snprintf(line, sizeof line, "%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%d,%d,%d", r->time,
                          r->u, r->v, curve(r->pressure), r->tilt_x, r->tilt_y, int(r->in_range),
                          int(r->tip), int(r->eraser), int(r->barrel));
    if (viewport) {
      double x = 0, y = 0;
      mappings.at(r->report_id).map(r->u, r->v, x, y);
      std::snprintf(line + n, sizeof line - n, ",%.9g,%.9g", x, y);
    }
    *out << line << '\n';
    ++rows;
  }
  out->flush();
  if (!*out) throw UsageError("writing the samples failed");
  std::fprintf(stderr, "hid replay: %s: %zu events, %zu pen/touch rows, %zu other reports\n",
               path.c_str(), events, rows, player->other_reports());
  return 0;
}

int run_record(const std::vector<std::string>& argv) {
  const Arguments args(argv, {"device", "seconds", "out"}, {});
  if (!args.positional().empty()) throw UsageError("unexpected argument " + args.positional()[0]);
  const std::string device_path = args.required("device");
  const double seconds = parse_number(args.required("seconds"), "--seconds");
  if (!(seconds > 0)) throw UsageError("--seconds must be positive");
  const std::string out_path = args.required("out");

  auto device = app::open_hid_device(device_path);
  std::string warning;
  const HidRecording rec = recording_header(
      *device, "recorded by sketch3d-cli hid record from " + device_path, &warning);
  if (!warning.empty())
    std::fprintf(stderr, "hid record: warning: %s (recording anyway)\n", warning.c_str());

  std::ofstream out(out_path);
  if (!out) throw UsageError(out_path + ": cannot write file");
  write_hid_header(out, rec);
  out.flush();

  using clock = std::chrono::steady_clock;
  const auto end = clock::now() + std::chrono::duration<double>(seconds);
  std::optional<clock::time_point> first;
  std::vector<std::uint8_t> buffer(16384);
  std::size_t count = 0;
  std::string lost;
  while (clock::now() < end) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - clock::now());
    std::size_t n = 0;
    try {
      n = device->read_report(buffer, int(std::clamp<long long>(left.count(), 1, 100)));
    } catch (const TabletDeviceError& e) {
      lost = e.what();
      break;
    }
    if (n == 0) continue;
    const auto now = clock::now();
    if (!first) first = now;
    HidEvent e;
    e.time_us = std::chrono::duration_cast<std::chrono::microseconds>(now - *first).count();
    e.data.assign(buffer.begin(), buffer.begin() + std::ptrdiff_t(n));
    write_hid_event(out, e);
    out.flush();  // an interrupted capture stays a valid file
    ++count;
  }
  if (!out) throw UsageError(out_path + ": writing failed");
  std::fprintf(stderr, "hid record: %zu reports from %s (%s) to %s\n", count, device_path.c_str(),
               rec.name.c_str(), out_path.c_str());
  if (!lost.empty()) {
    std::fprintf(stderr, "hid record: device lost: %s\n", lost.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

int run_hid(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError("hid needs a subcommand: list, replay or record");
  const std::string sub = args[0];
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (sub == "list") return run_list(rest);
  if (sub == "replay") return run_replay(rest);
  if (sub == "record") return run_record(rest);
  throw UsageError("unknown hid subcommand '" + sub + "' (list, replay or record)");
}

}  // namespace sketch::cli
