// SPDX-License-Identifier: BSD-3-Clause
// The report-descriptor parser on hand-written descriptors: every item kind, and hostile input.
#include "sketch/tablet/hid_descriptor.h"

#include <gtest/gtest.h>

#include "sketch/tablet/pen_fields.h"
#include "tablet_test_support.h"

namespace sketch::tablet::test {
namespace {

ReportDescriptor parse_hex(const std::string& hex) {
  const std::vector<std::uint8_t> b = hex_bytes(hex);
  return parse_report_descriptor(b);
}

/// The error message and offset of a descriptor that must not parse ("" if it parses).
std::string error_of(const std::string& hex, std::size_t* offset = nullptr) {
  try {
    parse_hex(hex);
  } catch (const HidDescriptorError& e) {
    if (offset) *offset = e.offset();
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(HidDescriptor, GlobalsLocalsAndOffsets) {
  // Pen app, ID 3: tip/barrel (2 bits), 6 pad, X 16 bits 0..1000 phys 0..50 cm e-1, Y 12 bits.
  const ReportDescriptor d = parse_hex(
      "05 0d 09 02 a1 01 85 03 09 42 09 44 15 00 25 01 75 01 95 02 81 02 95 06 81 03 "
      "05 01 09 30 26 e8 03 35 00 45 32 65 11 55 0f 75 10 95 01 81 02 "
      "09 31 75 0c 81 02 c0");
  EXPECT_TRUE(d.uses_report_ids);
  ASSERT_EQ(d.collections.size(), 1u);
  EXPECT_EQ(d.collections[0].type, CollectionType::application);
  EXPECT_EQ(d.collections[0].usage, usages::pen);
  ASSERT_EQ(d.fields.size(), 4u);
  const HidField& sw = d.fields[0];
  EXPECT_EQ(sw.bit_offset, 0u);
  EXPECT_EQ(sw.count, 2u);
  EXPECT_EQ(sw.element_usage(1), usages::barrel_switch);
  EXPECT_TRUE(d.fields[1].is_constant());
  EXPECT_TRUE(d.fields[1].usages.empty());
  const HidField& x = d.fields[2];
  EXPECT_EQ(x.bit_offset, 8u);
  EXPECT_EQ(x.element_usage(0), usages::x);
  EXPECT_EQ(x.logical_max, 1000);
  EXPECT_EQ(x.physical_max, 50);
  EXPECT_TRUE(x.unit.is_centimetre());
  EXPECT_EQ(x.unit.exponent, -1);
  EXPECT_NEAR(*x.unit.to_millimetres(), 1.0, 1e-12);
  const HidField& y = d.fields[3];
  EXPECT_EQ(y.bit_offset, 24u);
  EXPECT_EQ(y.bit_size, 12u);
  EXPECT_EQ(y.logical_max, 1000);                            // globals persist across main items
  EXPECT_EQ(d.report_bytes(ReportKind::input, 3), 1u + 5u);  // 36 bits -> 5 bytes + ID
  EXPECT_EQ(d.report_bytes(ReportKind::input, 4), 0u);
  EXPECT_EQ(d.report_ids(ReportKind::input), std::vector<std::uint8_t>{3});
}

TEST(HidDescriptor, SignedAndUnsignedMaxima) {
  // 0..65535 written as 26 ff ff (reads -1 signed), and -32768..32767 (16 00 80 26 ff 7f).
  const ReportDescriptor d = parse_hex(
      "05 01 09 30 15 00 26 ff ff 75 10 95 01 81 02 09 31 16 00 80 26 ff 7f 81 02 "
      "09 32 17 00 00 00 80 27 ff ff ff 7f 75 20 81 02");
  ASSERT_EQ(d.fields.size(), 3u);
  EXPECT_EQ(d.fields[0].logical_max, 65535);
  EXPECT_EQ(d.fields[1].logical_min, -32768);
  EXPECT_EQ(d.fields[1].logical_max, 32767);
  EXPECT_EQ(d.fields[2].logical_min, -2147483648LL);
  EXPECT_EQ(d.fields[2].logical_max, 2147483647LL);
  EXPECT_FALSE(d.uses_report_ids);
  EXPECT_EQ(d.report_bytes(ReportKind::input, 0), 8u);
}

TEST(HidDescriptor, UnitExponentNibbleAndByte) {
  const ReportDescriptor d =
      parse_hex("09 30 75 08 95 01 55 0d 81 02 55 fd 81 02 55 02 81 02 65 14 55 00 81 02");
  EXPECT_EQ(d.fields[0].unit.exponent, -3);
  EXPECT_EQ(d.fields[1].unit.exponent, -3);
  EXPECT_EQ(d.fields[2].unit.exponent, 2);
  EXPECT_TRUE(d.fields[3].unit.is_degree());
  EXPECT_DOUBLE_EQ(*d.fields[3].unit.to_degrees(), 1.0);
  HidUnit rad{0x12, 0};
  EXPECT_NEAR(*rad.to_degrees(), 57.29577951308232, 1e-12);
  HidUnit inch3{0x33, -3};
  EXPECT_FALSE(inch3.to_millimetres());
  EXPECT_EQ(inch3.length_power(), 3);
}

TEST(HidDescriptor, ExtendedUsagesAndRanges) {
  // 4-byte usage carries its own page; usage range on the button page; 4-byte min/max.
  const ReportDescriptor d = parse_hex(
      "05 01 0b 42 00 0d 00 0b 30 00 01 00 75 08 95 02 81 02 "
      "05 09 19 01 29 03 75 01 95 05 81 02 "
      "1b 01 00 0d ff 2b 03 00 0d ff 95 03 81 02");
  ASSERT_EQ(d.fields.size(), 3u);
  EXPECT_EQ(d.fields[0].element_usage(0), usages::tip_switch);
  EXPECT_EQ(d.fields[0].element_usage(1), usages::x);
  const HidField& b = d.fields[1];
  ASSERT_EQ(b.usages.size(), 3u);
  EXPECT_EQ(b.usages[0], make_usage(0x09, 1));
  EXPECT_EQ(b.usages[2], make_usage(0x09, 3));
  EXPECT_EQ(b.element_usage(4), make_usage(0x09, 3));  // the last repeats
  EXPECT_EQ(d.fields[2].usages[2], make_usage(0xFF0D, 3));
  EXPECT_EQ(usage_to_string(make_usage(0xFF0D, 0x130)), "ff0d:0130");
}

TEST(HidDescriptor, ArrayItemsListTheirSelectableUsages) {
  const ReportDescriptor d = parse_hex("05 07 19 e0 29 e7 15 00 25 e7 75 08 95 06 81 00");
  ASSERT_EQ(d.fields.size(), 1u);
  EXPECT_FALSE(d.fields[0].is_variable());
  EXPECT_EQ(d.fields[0].usages.size(), 8u);
}

TEST(HidDescriptor, PushPopRestoresGlobals) {
  const ReportDescriptor d =
      parse_hex("75 08 95 01 a4 65 13 55 0d 75 10 09 30 81 02 b4 09 31 81 02");
  ASSERT_EQ(d.fields.size(), 2u);
  EXPECT_EQ(d.fields[0].bit_size, 16u);
  EXPECT_EQ(d.fields[0].unit.code, 0x13u);
  EXPECT_EQ(d.fields[1].bit_size, 8u);
  EXPECT_EQ(d.fields[1].unit.code, 0u);
  EXPECT_EQ(d.fields[1].unit.exponent, 0);
  EXPECT_EQ(d.fields[1].bit_offset, 16u);
}

TEST(HidDescriptor, LongItemsAreSkipped) {
  const ReportDescriptor d = parse_hex("fe 03 10 aa bb cc 09 30 75 08 95 01 81 02");
  ASSERT_EQ(d.fields.size(), 1u);
  std::size_t at = 99;
  EXPECT_TRUE(contains(error_of("09 30 fe 05 10 aa bb", &at), "long item data truncated"));
  EXPECT_EQ(at, 2u);
  EXPECT_TRUE(contains(error_of("fe 05"), "long item header truncated"));
}

TEST(HidDescriptor, NestedCollectionsAndApplications) {
  const ReportDescriptor d =
      parse_hex("05 0d 09 04 a1 01 09 22 a1 02 09 42 75 01 95 01 81 02 c0 c0 09 02 a1 01 c0");
  ASSERT_EQ(d.collections.size(), 3u);
  EXPECT_EQ(d.collections[1].parent, 0);
  EXPECT_EQ(d.collections[1].depth, 1);
  EXPECT_EQ(d.collections[1].type, CollectionType::logical);
  EXPECT_EQ(d.collections[1].usage, usages::finger);
  EXPECT_EQ(d.fields[0].collection, 1);
  EXPECT_EQ(d.application_of(1), 0);
  EXPECT_TRUE(d.is_inside(1, 0));
  EXPECT_FALSE(d.is_inside(1, 2));
}

// ---- hostile input: a clear error, never a read out of bounds --------------------------------

TEST(HidDescriptorHostile, UnbalancedCollections) {
  std::size_t at = 0;
  EXPECT_TRUE(contains(error_of("09 30 c0", &at), "End Collection without a matching Collection"));
  EXPECT_EQ(at, 2u);
  const std::string open = error_of("05 0d 09 02 a1 01 09 20 a1 00 c0", &at);
  EXPECT_TRUE(contains(open, "1 collection(s) not closed")) << open;
  EXPECT_TRUE(contains(open, "Collection at byte 4")) << open;
  EXPECT_EQ(at, 11u);
  // 65 nested collections.
  std::string deep;
  for (int i = 0; i < 65; ++i)
    deep += "a1 00 ";
  EXPECT_TRUE(contains(error_of(deep), "nested deeper than 64"));
}

TEST(HidDescriptorHostile, TruncatedItems) {
  std::size_t at = 0;
  EXPECT_TRUE(contains(error_of("05 0d 26 ff", &at), "needs 2 data bytes, 1 left"));
  EXPECT_EQ(at, 2u);
  EXPECT_TRUE(contains(error_of("27 01 02 03"), "needs 4 data bytes, 3 left"));
  EXPECT_TRUE(contains(error_of("05"), "needs 1 data bytes, 0 left"));
}

TEST(HidDescriptorHostile, AbsurdSizesAndCounts) {
  EXPECT_TRUE(contains(error_of("75 ff 76 01 01 95 01 81 02"), "Report Size 257 bits"));
  EXPECT_TRUE(contains(error_of("75 08 97 ff ff ff ff 81 02"), "Report Count 4294967295"));
  // 64 items of 256 bits x 12288 would be far beyond the 16 KiB report limit.
  EXPECT_TRUE(contains(error_of("76 00 01 96 00 30 81 02 81 02 81 02 81 02 81 02"),
                       "more than the limit of 131072"));
  // A usage range of 65536 usages on an array of huge count stays within the usage cap.
  EXPECT_NO_THROW(parse_hex("19 00 2a ff ff 75 08 96 00 30 81 00"));
}

TEST(HidDescriptorHostile, ReportIdRules) {
  EXPECT_TRUE(contains(error_of("85 00"), "Report ID 0 is not 1..255"));
  EXPECT_TRUE(contains(error_of("86 00 01"), "Report ID 256 is not 1..255"));
  EXPECT_TRUE(contains(error_of("75 08 95 01 81 02 85 01 81 02"),
                       "Report ID after main items that had no report ID"));
}

TEST(HidDescriptorHostile, PushPopMisuse) {
  EXPECT_TRUE(contains(error_of("b4"), "Pop without a matching Push"));
  std::string pushes;
  for (int i = 0; i < 17; ++i)
    pushes += "a4 ";
  EXPECT_TRUE(contains(error_of(pushes), "Push nested deeper than 16"));
}

TEST(HidDescriptorHostile, BadItemsAndUsageRanges) {
  EXPECT_TRUE(contains(error_of("0c"), "reserved item type 3"));
  EXPECT_TRUE(contains(error_of("f4"), "unknown global item tag 0x0f"));
  EXPECT_TRUE(contains(error_of("d0"), "unknown main item tag 0x0d"));
  EXPECT_TRUE(contains(error_of("29 05"), "Usage Maximum without a Usage Minimum"));
  EXPECT_TRUE(contains(error_of("19 05 29 01"), "below the Usage Minimum"));
  EXPECT_TRUE(contains(error_of("1b 01 00 01 00 2b 05 00 02 00"), "different usage pages"));
  EXPECT_TRUE(contains(error_of("07 00 00 01 00"), "wider than 16 bits"));
}

TEST(HidDescriptorHostile, LimitsAreConfigurable) {
  DescriptorLimits tight;
  tight.max_descriptor_bytes = 4;
  const std::vector<std::uint8_t> b = hex_bytes("05 01 09 30 75 08");
  EXPECT_THROW(parse_report_descriptor(b, tight), HidDescriptorError);
  tight = {};
  tight.max_fields = 1;
  const std::vector<std::uint8_t> two = hex_bytes("75 08 95 01 81 02 81 02");
  EXPECT_THROW(parse_report_descriptor(two, tight), HidDescriptorError);
}

TEST(PenFieldMapHostile, NoPenInAMouse) {
  const ReportDescriptor d =
      parse_hex("05 01 09 02 a1 01 09 30 09 31 15 81 25 7f 75 08 95 02 81 06 c0");
  try {
    build_pen_field_map(d);
    FAIL() << "a mouse is not a pen";
  } catch (const NoPenCollectionError& e) {
    EXPECT_TRUE(contains(e.what(), "no pen collection found"));
    EXPECT_TRUE(contains(e.what(), "0001:0002"));
  }
}

TEST(PenFieldMapHostile, EmptyRangesAndWideFieldsAreRejected) {
  // X with logical 5..5, and a 40-bit Y: the report is unusable and the error says why.
  const ReportDescriptor d = parse_hex(
      "05 0d 09 02 a1 01 05 01 09 30 15 05 25 05 75 10 95 01 81 02 09 31 15 00 25 01 75 28 81 02 "
      "c0");
  try {
    build_pen_field_map(d);
    FAIL();
  } catch (const NoPenCollectionError& e) {
    EXPECT_TRUE(contains(e.what(), "report 0: X/Y missing, wider than 32 bits")) << e.what();
  }
}

TEST(PenFieldMap, DigitizerWithoutInRangeOrPressure) {
  // Minimal pen: tip bit and 7 pad bits, X/Y 8 bits; no ID. Unusable tilt (empty range) dropped.
  const ReportDescriptor d = parse_hex(
      "05 0d 09 02 a1 01 09 42 15 00 25 01 75 01 95 01 81 02 95 07 81 03 "
      "05 01 09 30 09 31 26 ff 00 75 08 95 02 81 02 05 0d 09 3d 15 00 25 00 95 01 81 02 c0");
  const PenFieldMap m = build_pen_field_map(d);
  ASSERT_EQ(m.reports.size(), 1u);
  EXPECT_FALSE(m.uses_report_ids);
  EXPECT_EQ(m.reports[0].report_bytes, 4u);
  EXPECT_FALSE(m.reports[0].in_range.present());
  EXPECT_FALSE(m.reports[0].pressure.present());
  EXPECT_FALSE(m.reports[0].tilt_x.present());
  EXPECT_EQ(m.reports[0].y.bit_offset, 16u);
  EXPECT_NE(describe(m).find("x bit 8 size 8 logical 0..255"), std::string::npos) << describe(m);
}

}  // namespace
}  // namespace sketch::tablet::test
