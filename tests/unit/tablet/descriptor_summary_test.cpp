// SPDX-License-Identifier: BSD-3-Clause
// Cross-check with a second, independent descriptor walker: every .hid file in tests/data/hid
// carries the summary that the data set's tools/hidsummary.py printed (application collections,
// report IDs and sizes, pen fields). Our parser must agree with all of it.
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <set>

#include "tablet_test_support.h"

namespace sketch::tablet::test {
namespace {

struct SummaryField {
  std::uint32_t bit, size;
  long long lmin, lmax;
  bool has_phys = false;
  long long pmin = 0, pmax = 0;
};

struct Summary {
  std::vector<std::string> applications;
  std::map<std::pair<std::string, int>, std::size_t> report_bytes;  ///< (kind, id) -> bytes
  std::map<int, std::map<std::string, SummaryField>> fields;        ///< first of each name
};

Summary summary_of(const HidRecording& rec) {
  Summary s;
  const std::regex apps(R"(^\s+application collections: (.*)$)");
  const std::regex report(R"(^\s+(Input|Feature|Output) report ID (\d+): (\d+) bytes incl\. ID)");
  const std::regex field(
      R"(^\s+(\S+)\s+bit\s+(\d+) size\s+(\d+) logical (-?\d+)\.\.(-?\d+)(?: phys (-?\d+)\.\.(-?\d+))?)");
  int current = -1;
  std::smatch m;
  for (const std::string& c : rec.comments) {
    if (std::regex_search(c, m, apps)) {
      const std::regex item(R"([0-9a-f]{4}:[0-9a-f]{4})");
      const std::string list = m[1];
      for (auto it = std::sregex_iterator(list.begin(), list.end(), item);
           it != std::sregex_iterator(); ++it)
        s.applications.push_back(it->str());
    } else if (std::regex_search(c, m, report)) {
      s.report_bytes[{m[1], std::stoi(m[2])}] = std::stoul(m[3]);
      current = m[1] == "Input" ? std::stoi(m[2]) : -1;
    } else if (current >= 0 && std::regex_search(c, m, field)) {
      SummaryField f{std::uint32_t(std::stoul(m[2])), std::uint32_t(std::stoul(m[3])),
                     std::stoll(m[4]), std::stoll(m[5])};
      if (m[6].matched) {
        f.has_phys = true;
        f.pmin = std::stoll(m[6]);
        f.pmax = std::stoll(m[7]);
      }
      s.fields[current].emplace(m[1], f);  // keeps the first occurrence
    }
  }
  return s;
}

class DescriptorSummary : public ::testing::TestWithParam<std::string> {};

TEST_P(DescriptorSummary, ParserAgreesWithTheDataSetsOwnWalker) {
  const HidRecording rec = load(GetParam());
  const Summary s = summary_of(rec);
  ASSERT_FALSE(s.applications.empty()) << "no summary in " << GetParam();
  ASSERT_FALSE(s.report_bytes.empty());
  const ReportDescriptor d = parse_report_descriptor(rec.descriptor);

  std::vector<std::string> apps;
  for (const HidCollection& c : d.collections)
    if (c.parent < 0 && c.type == CollectionType::application)
      apps.push_back(usage_to_string(c.usage));
  EXPECT_EQ(apps, s.applications);

  std::map<std::pair<std::string, int>, std::size_t> ours;
  const std::pair<ReportKind, const char*> kinds[] = {{ReportKind::input, "Input"},
                                                      {ReportKind::output, "Output"},
                                                      {ReportKind::feature, "Feature"}};
  for (const auto& [kind, name] : kinds)
    for (std::uint8_t id : d.report_ids(kind))
      ours[{name, id}] = d.report_bytes(kind, id);
  EXPECT_EQ(ours, s.report_bytes);

  std::size_t compared = 0;
  std::optional<PenFieldMap> map;
  try {
    map = build_pen_field_map(d);
  } catch (const NoPenCollectionError&) {
  }
  for (const auto& [id, fields] : s.fields) {
    const PenReportLayout* r = map ? map->find(std::uint8_t(id)) : nullptr;
    if (r == nullptr) continue;  // vendor-page reports (Wacom:X ...) are not pen reports here
    const std::map<std::string, const PenField*> by_name = {{"X", &r->x},
                                                            {"Y", &r->y},
                                                            {"TipPressure", &r->pressure},
                                                            {"XTilt", &r->tilt_x},
                                                            {"YTilt", &r->tilt_y}};
    for (const auto& [name, f] : fields) {
      SCOPED_TRACE(GetParam() + " report " + std::to_string(id) + " " + name);
      const auto ours_field = by_name.find(name);
      ASSERT_NE(ours_field, by_name.end());
      const PenField& p = *ours_field->second;
      EXPECT_EQ(p.bit_offset, f.bit);
      EXPECT_EQ(p.bit_size, f.size);
      EXPECT_EQ(p.logical_min, f.lmin);
      EXPECT_EQ(p.logical_max, f.lmax);
      EXPECT_EQ(p.has_physical(), f.has_phys);
      if (f.has_phys) {
        EXPECT_EQ(p.physical_min, f.pmin);
        EXPECT_EQ(p.physical_max, f.pmax);
      }
      ++compared;
    }
  }
  if (map) EXPECT_GE(compared, 5u);  // every pen report lists at least X, Y, pressure, tilts
}

INSTANTIATE_TEST_SUITE_P(
    AllTablets, DescriptorSummary,
    ::testing::Values("huion_hs610_256c_006d.hid", "huion_kamvas_pro_19_256c_006b.hid",
                      "ugee_m708_v2_28bd_0907.hid", "wacom_intuos_pro_m_pth660_056a_0357.hid",
                      "wacom_intuos_s_ctl4100_056a_0374.hid",
                      "wacom_one_ctc4110wl_android_0531_0104.hid",
                      "xppen_artist_16_pro_28bd_900a.hid", "xppen_artist_pro_16_28bd_094b.hid",
                      "xppen_artist_pro_16_gen2_28bd_095b.hid"),
    [](const ::testing::TestParamInfo<std::string>& info) {
      std::string n = info.param.substr(0, info.param.size() - 4);
      for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return n;
    });

}  // namespace
}  // namespace sketch::tablet::test
