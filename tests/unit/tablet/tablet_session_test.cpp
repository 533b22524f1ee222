// SPDX-License-Identifier: BSD-3-Clause
// The session over a fake device (a recording): strokes, unplugging mid-stroke, stopping, and
// reports that do not fit the descriptor.
#include "sketch/tablet/tablet_session.h"

#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <thread>

#include "recording_device.h"
#include "sketch/tablet/report_encoder.h"
#include "tablet_test_support.h"

namespace sketch::tablet::test {
namespace {

using sketch::test::RecordingDevice;

struct Log {
  std::mutex mutex;
  std::vector<std::string> events;
  std::size_t reports = 0, samples = 0;
  std::string end_message;

  void add(const std::string& e) {
    std::lock_guard lock(mutex);
    events.push_back(e);
  }
};

TabletCallbacks callbacks(Log& log) {
  TabletCallbacks cb;
  cb.on_report = [&log](const TabletReport&) { ++log.reports; };
  cb.on_stroke_begin = [&log](const TabletReport& r) {
    log.add(r.eraser_end() ? "begin eraser" : "begin");
  };
  cb.on_stroke_sample = [&log](const TabletReport&) { ++log.samples; };
  cb.on_stroke_end = [&log](StrokeEnd e) {
    log.add(e == StrokeEnd::pen_lifted ? "end lifted" : "end interrupted");
  };
  cb.on_session_end = [&log](SessionEnd e, const std::string& m) {
    log.add(e == SessionEnd::device_lost ? "lost" : "stopped");
    log.end_message = m;
  };
  return cb;
}

/// A recording of `states` through the HS610 descriptor.
HidRecording hs610_with(const std::vector<TabletReport>& states) {
  HidRecording rec = load("huion_hs610_256c_006d.hid");
  const PenFieldMap map = pen_map(rec);
  rec.events.clear();
  for (std::size_t i = 0; i < states.size(); ++i) {
    TabletReport s = states[i];
    s.raw = quantise(map.reports[0], s);
    rec.events.push_back({std::int64_t(i) * 5000, encode_report(map, map.reports[0], s), 0});
  }
  return rec;
}

TabletReport state(bool in_range, bool tip) {
  TabletReport r;
  r.in_range = in_range;
  r.tip = tip;
  r.u = r.v = 0.5;
  r.pressure = tip ? 0.5 : 0;
  return r;
}

TEST(StrokeTracker, TipDownToTipUp) {
  Log log;
  const TabletCallbacks cb = callbacks(log);
  StrokeTracker t(cb);
  for (bool tip : {false, true, true, true, false, false, true, false})
    t.feed(state(true, tip));
  EXPECT_EQ(log.events, (std::vector<std::string>{"begin", "end lifted", "begin", "end lifted"}));
  EXPECT_EQ(log.samples, 4u);
  EXPECT_FALSE(t.in_stroke());
  t.feed(state(true, true));
  t.finish(StrokeEnd::interrupted);
  t.finish(StrokeEnd::interrupted);  // nothing left to finish
  EXPECT_EQ(log.events.back(), "end interrupted");
  EXPECT_EQ(log.events.size(), 6u);
}

TEST(StrokeTracker, TouchDoesNotDrawUnlessAsked) {
  Log log;
  const TabletCallbacks cb = callbacks(log);
  TabletReport touch = state(true, true);
  touch.kind = DigitizerKind::touch;
  StrokeTracker pen_only(cb);
  pen_only.feed(touch);
  EXPECT_TRUE(log.events.empty());
  StrokeTracker both(cb, true);
  both.feed(touch);
  EXPECT_EQ(log.events, std::vector<std::string>{"begin"});
}

TEST(TabletSession, UnplugMidStrokeFinishesTheStrokeAndTellsTheCaller) {
  // Hover, then tip down for 3 reports, then the device disappears with the tip still down.
  const HidRecording rec =
      hs610_with({state(true, false), state(true, true), state(true, true), state(true, true)});
  Log log;
  TabletSession session(std::make_unique<RecordingDevice>(rec, RecordingDevice::AtEnd::unplug),
                        callbacks(log));
  session.start();
  session.wait();
  EXPECT_TRUE(session.finished());
  EXPECT_EQ(log.events, (std::vector<std::string>{"begin", "end interrupted", "lost"}));
  EXPECT_EQ(log.end_message, "device disconnected (end of recording)");
  EXPECT_EQ(log.reports, 4u);
  EXPECT_EQ(log.samples, 3u);
  EXPECT_EQ(session.reports(), 4u);
  session.stop();  // after the end: harmless
}

TEST(TabletSession, StopEndsCleanly) {
  HidRecording rec = hs610_with({state(true, false), state(true, true)});
  Log log;
  auto device = std::make_unique<RecordingDevice>(rec, RecordingDevice::AtEnd::idle);
  RecordingDevice* raw = device.get();
  TabletSession session(std::move(device), callbacks(log));
  session.read_timeout_ms = 5;
  session.start();
  for (int i = 0; i < 2000 && raw->delivered() < 2; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  session.stop();
  EXPECT_EQ(log.events, (std::vector<std::string>{"begin", "end interrupted", "stopped"}));
  EXPECT_THROW(session.start(), TabletError);
}

TEST(TabletSession, BadReportsAreCountedAndSkipped) {
  HidRecording rec = hs610_with({state(true, true), state(true, false)});
  rec.events.insert(rec.events.begin() + 1, HidEvent{1, {0x0a, 0x01}, 0});  // truncated
  rec.events.insert(rec.events.begin() + 1, HidEvent{2, {0x33, 0x01}, 0});  // unknown ID
  Log log;
  TabletSession session(std::make_unique<RecordingDevice>(rec, RecordingDevice::AtEnd::unplug),
                        callbacks(log));
  session.start();
  session.wait();
  EXPECT_EQ(session.bad_reports(), 2u);
  EXPECT_EQ(session.reports(), 2u);
  EXPECT_EQ(log.events, (std::vector<std::string>{"begin", "end lifted", "lost"}));
}

TEST(TabletSession, ADeviceWithoutAPenFailsBeforeAnyThread) {
  const HidRecording rec = load("wacom_intuos_s_ctl4100_056a_0374.hid");
  Log log;
  TabletSession session(std::make_unique<RecordingDevice>(rec, RecordingDevice::AtEnd::unplug),
                        callbacks(log));
  EXPECT_THROW(session.start(), NoPenCollectionError);
  EXPECT_TRUE(log.events.empty());
}

TEST(RecordingDevice, RealtimePacingWaitsForTimestamps) {
  HidRecording rec = hs610_with({state(true, false), state(true, false)});
  rec.events[1].time_us = 40'000;
  RecordingDevice dev(rec, RecordingDevice::AtEnd::unplug, true);
  std::vector<std::uint8_t> buf(64);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(dev.read_report(buf, 100), 10u);
  EXPECT_EQ(dev.read_report(buf, 100), 10u);
  EXPECT_GE(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(35));
  EXPECT_THROW(dev.read_report(buf, 10), TabletDeviceError);
  EXPECT_EQ(dev.info().vendor_id, 0x256c);
}

}  // namespace
}  // namespace sketch::tablet::test
