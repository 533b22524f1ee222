// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/tablet/hid_recording.h"

#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <string_view>

namespace sketch::tablet {

namespace {

class LineParser {
 public:
  LineParser(const std::string& file, std::size_t line, std::string_view text)
      : file_(file), line_(line), text_(text) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw ParseError::at_line(file_, line_, what);
  }

  /// Next whitespace-separated token, empty at the end of the line.
  std::string_view token() {
    while (pos_ < text_.size() && is_space(text_[pos_]))
      ++pos_;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_]))
      ++pos_;
    return text_.substr(start, pos_ - start);
  }

  std::string_view rest() {
    while (pos_ < text_.size() && is_space(text_[pos_]))
      ++pos_;
    std::string_view r = text_.substr(pos_);
    while (!r.empty() && is_space(r.back()))
      r.remove_suffix(1);
    pos_ = text_.size();
    return r;
  }

  std::uint64_t number(std::string_view what, int base, std::uint64_t max) {
    const std::string_view t = token();
    if (t.empty()) fail("missing " + std::string(what));
    std::uint64_t v = 0;
    for (char c : t) {
      const int d = digit(c, base);
      if (d < 0) fail(std::string(what) + " '" + std::string(t) + "' is not a number");
      v = v * base + d;
      if (v > max)
        fail(std::string(what) + " " + std::string(t) + " is more than " + std::to_string(max));
    }
    return v;
  }

  /// "<len> <hex bytes...>" with the count checked against the length.
  std::vector<std::uint8_t> bytes(std::string_view what, std::size_t max_len) {
    const std::size_t len = number(std::string(what) + " length", 10, max_len);
    std::vector<std::uint8_t> out;
    out.reserve(len);
    for (std::string_view t = token(); !t.empty(); t = token()) {
      if (t.size() > 2 || digit(t[0], 16) < 0 || (t.size() == 2 && digit(t[1], 16) < 0))
        fail(std::string(what) + " byte '" + std::string(t) + "' is not a hex byte");
      if (out.size() == len)
        fail(std::string(what) + " has more than the " + std::to_string(len) +
             " bytes its length says");
      out.push_back(
          std::uint8_t(t.size() == 1 ? digit(t[0], 16) : digit(t[0], 16) * 16 + digit(t[1], 16)));
    }
    if (out.size() != len)
      fail(std::string(what) + " length says " + std::to_string(len) + " bytes but " +
           std::to_string(out.size()) + " follow");
    return out;
  }

  void end() {
    if (!token().empty()) fail("unexpected text at the end of the line");
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }
  static int digit(char c, int base) {
    int d = -1;
    if (c >= '0' && c <= '9') d = c - '0';
    if (c >= 'a' && c <= 'f') d = c - 'a' + 10;
    if (c >= 'A' && c <= 'F') d = c - 'A' + 10;
    return d < base ? d : -1;
  }

  const std::string& file_;
  std::size_t line_;
  std::string_view text_;
  std::size_t pos_ = 0;
};

std::int64_t parse_time(LineParser& p) {
  const std::string_view t = p.token();
  const std::size_t dot = t.find('.');
  if (t.empty() || dot == std::string_view::npos || dot == 0 || dot + 1 == t.size() ||
      t.size() - dot - 1 > 6)
    p.fail("timestamp '" + std::string(t) + "' is not <seconds>.<microseconds>");
  std::int64_t sec = 0;
  for (std::size_t i = 0; i < dot; ++i) {
    if (t[i] < '0' || t[i] > '9')
      p.fail("timestamp '" + std::string(t) + "' is not <seconds>.<microseconds>");
    sec = sec * 10 + (t[i] - '0');
    if (sec > 1'000'000'000'000) p.fail("timestamp '" + std::string(t) + "' is too large");
  }
  std::int64_t usec = 0;
  std::size_t digits = 0;
  for (std::size_t i = dot + 1; i < t.size(); ++i, ++digits) {
    if (t[i] < '0' || t[i] > '9')
      p.fail("timestamp '" + std::string(t) + "' is not <seconds>.<microseconds>");
    usec = usec * 10 + (t[i] - '0');
  }
  for (; digits < 6; ++digits)
    usec *= 10;
  return sec * 1'000'000 + usec;
}

}  // namespace

HidRecording read_hid_recording(std::istream& in, const std::string& file,
                                const RecordingLimits& limits) {
  HidRecording rec;
  bool have_descriptor = false;
  std::string text;
  std::size_t line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (text.size() > limits.max_line_bytes)
      throw ParseError::at_line(
          file, line, "line longer than " + std::to_string(limits.max_line_bytes) + " bytes");
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.find_first_not_of(" \t") == std::string::npos) continue;
    if (text[0] == '#') {
      rec.comments.push_back(text.substr(1));
      continue;
    }
    if (text.size() < 2 || text[1] != ':')
      throw ParseError::at_line(file, line, "not a hid-recorder line (expected 'X: ...')");
    LineParser p(file, line, std::string_view(text).substr(2));
    switch (text[0]) {
      case 'D':
        if (p.number("device index", 10, 1'000'000) != 0)
          p.fail("recordings of more than one device are not supported (only D: 0)");
        p.end();
        break;
      case 'N':
        rec.name = std::string(p.rest());
        break;
      case 'P':
        rec.phys = std::string(p.rest());
        break;
      case 'I':
        rec.bus = std::uint32_t(p.number("bus", 16, 0xFFFF));
        rec.vendor_id = std::uint16_t(p.number("vendor ID", 16, 0xFFFF));
        rec.product_id = std::uint16_t(p.number("product ID", 16, 0xFFFF));
        p.end();
        break;
      case 'R':
        if (have_descriptor) p.fail("second R: line (one report descriptor per recording)");
        rec.descriptor = p.bytes("report descriptor", limits.max_descriptor_bytes);
        if (rec.descriptor.empty()) p.fail("empty report descriptor");
        rec.descriptor_line = line;
        have_descriptor = true;
        break;
      case 'E': {
        if (!have_descriptor) p.fail("E: line before the R: report descriptor line");
        if (rec.events.size() >= limits.max_events)
          p.fail("more than " + std::to_string(limits.max_events) + " events");
        HidEvent e;
        e.time_us = parse_time(p);
        e.data = p.bytes("event", limits.max_event_bytes);
        if (e.data.empty()) p.fail("empty event");
        e.line = line;
        rec.events.push_back(std::move(e));
        break;
      }
      default:
        p.fail(std::string("unknown line type '") + text[0] + ":'");
    }
  }
  if (in.bad()) throw ParseError::at_line(file, line, "read error");
  if (!have_descriptor)
    throw ParseError::at_line(file, line, "no R: line (the report descriptor) in the file");
  return rec;
}

HidRecording read_hid_recording_file(const std::string& path, const RecordingLimits& limits) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError::at_line(path, 0, "cannot open file");
  return read_hid_recording(in, path, limits);
}

namespace {

void write_bytes(std::ostream& out, const std::vector<std::uint8_t>& bytes) {
  out << bytes.size();
  char buf[4];
  for (std::uint8_t b : bytes) {
    std::snprintf(buf, sizeof buf, " %02x", unsigned(b));
    out << buf;
  }
  out << '\n';
}

}  // namespace

void write_hid_header(std::ostream& out, const HidRecording& rec) {
  for (const std::string& c : rec.comments)
    out << '#' << c << '\n';
  out << "N: " << rec.name << '\n';
  if (!rec.phys.empty()) out << "P: " << rec.phys << '\n';
  out << "R: ";
  write_bytes(out, rec.descriptor);
  char buf[48];
  std::snprintf(buf, sizeof buf, "I: %x %04x %04x\n", unsigned(rec.bus), unsigned(rec.vendor_id),
                unsigned(rec.product_id));
  out << buf;
}

void write_hid_event(std::ostream& out, const HidEvent& e) {
  const std::int64_t t = e.time_us < 0 ? 0 : e.time_us;
  char buf[64];
  std::snprintf(buf, sizeof buf, "E: %06" PRId64 ".%06" PRId64 " ", t / 1'000'000, t % 1'000'000);
  out << buf;
  write_bytes(out, e.data);
}

void write_hid_recording(std::ostream& out, const HidRecording& rec) {
  write_hid_header(out, rec);
  for (const HidEvent& e : rec.events)
    write_hid_event(out, e);
}

}  // namespace sketch::tablet
