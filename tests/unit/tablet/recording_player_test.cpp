// SPDX-License-Identifier: BSD-3-Clause
// RecordingPlayer: the one replay path. Its reports must be exactly what ReportDecoder makes of
// each event, timed from the first event, with undecodable events skipped (counted) or thrown.
#include "sketch/tablet/recording_player.h"

#include <gtest/gtest.h>

#include "sketch/tablet/hid_descriptor.h"
#include "sketch/tablet/report_decoder.h"
#include "tablet_test_support.h"

namespace sketch::tablet {
namespace {

HidRecording shifted(HidRecording rec, std::int64_t offset_us) {
  for (HidEvent& e : rec.events)
    e.time_us += offset_us;
  return rec;
}

TEST(RecordingPlayer, PlaysEveryEventAsTheDecoderReadsItTimedFromTheFirstEvent) {
  // A real recording, its timestamps moved so that the first event is not at zero.
  const HidRecording rec = shifted(test::load("huion_hs610_256c_006d.hid"), 1'250'000);
  ASSERT_GT(rec.events.size(), 10u);
  const ReportDecoder decoder(build_pen_field_map(parse_report_descriptor(rec.descriptor)));
  RecordingPlayer player(rec);
  const std::int64_t t0 = rec.events.front().time_us;
  std::size_t reports = 0, others = 0;
  for (const HidEvent& e : rec.events) {
    ASSERT_FALSE(player.done());
    EXPECT_EQ(player.next_due_us(), e.time_us - t0);
    const std::optional<TabletReport> got = player.play_next();
    const std::optional<TabletReport> want = decoder.decode(e.data, double(e.time_us - t0) * 1e-6);
    ASSERT_EQ(got.has_value(), want.has_value());
    if (!got) {
      ++others;
      continue;
    }
    ++reports;
    EXPECT_EQ(got->time, want->time);
    EXPECT_EQ(got->u, want->u);
    EXPECT_EQ(got->v, want->v);
    EXPECT_EQ(got->pressure, want->pressure);
    EXPECT_EQ(got->tip, want->tip);
  }
  EXPECT_TRUE(player.done());
  EXPECT_EQ(player.played(), rec.events.size());
  EXPECT_EQ(player.other_reports(), others);
  EXPECT_GT(reports, 0u);
  EXPECT_EQ(player.bad_reports(), 0u);
}

TEST(RecordingPlayer, SkipsOrThrowsOnAnEventTheDescriptorCannotDecode) {
  HidRecording rec = test::load("huion_hs610_256c_006d.hid");
  ASSERT_GT(rec.events.size(), 3u);
  rec.events[1].data.resize(1);  // shorter than any report the descriptor declares
  {
    RecordingPlayer player(rec);  // skip, as a live session does
    while (!player.done())
      player.play_next();
    EXPECT_EQ(player.bad_reports(), 1u);
    EXPECT_EQ(player.played(), rec.events.size());
  }
  RecordingPlayer strict(rec, RecordingPlayer::BadReports::fail);
  strict.play_next();
  EXPECT_THROW(strict.play_next(), HidReportError);
  EXPECT_EQ(strict.played(), 2u);  // the caller can name the event that failed
}

TEST(RecordingPlayer, RewindPlaysTheSameReportsAgain) {
  const HidRecording rec = test::load("huion_hs610_256c_006d.hid");
  RecordingPlayer player(rec);
  std::vector<double> first;
  while (!player.done())
    if (auto r = player.play_next()) first.push_back(r->u + r->v + r->pressure + r->time);
  player.rewind();
  EXPECT_EQ(player.played(), 0u);
  EXPECT_EQ(player.other_reports(), 0u);
  std::vector<double> second;
  while (!player.done())
    if (auto r = player.play_next()) second.push_back(r->u + r->v + r->pressure + r->time);
  EXPECT_EQ(first, second);
}

TEST(RecordingPlayer, ARecordingWithoutAPenCollectionIsRefused) {
  HidRecording rec = test::load("huion_hs610_256c_006d.hid");
  rec.descriptor = {0x05, 0x01, 0x09, 0x06, 0xa1, 0x01, 0xc0};  // a keyboard collection, empty
  EXPECT_THROW(RecordingPlayer{rec}, TabletError);
}

}  // namespace
}  // namespace sketch::tablet
