// The Xsens MT Manager text export importer (xsens_import.h) on small files written here: the
// layout, the units, PacketCounter wrap and dropouts, empty fields, bad input with its line.
#include "rehab/motion/xsens_import.h"

#include <gtest/gtest.h>
#include <sstream>

namespace rehab::motion {
namespace {

const char* kXsensHeader = "// General information:\n"
                           "//  MT Manager version: 2022.0.0\n"
                           "// Update Rate: 100.0Hz\n"
                           "// Filter Profile: general\n";

std::string exportText(const std::string& rows) {
    return std::string(kXsensHeader) +
           "PacketCounter,SampleTimeFine,Acc_X,Acc_Y,Acc_Z,Gyr_X,Gyr_Y,Gyr_Z,Mag_X,Mag_Y,Mag_Z,"
           "Quat_q0,Quat_q1,Quat_q2,Quat_q3\n" +
           rows;
}

Result<XsensExport> parseXsens(const std::string& text) {
    std::istringstream in(text);
    return readXsensExport(in, "thigh.txt");
}

TEST(XsensImport, ReadsTheLayoutAndUnits) {
    const Result<XsensExport> e =
        parseXsens(exportText("100,1000,0.1,0.2,9.8,0.01,0.02,0.03,0.4,-0.2,-0.8,1,0,0,0\n"
                              "101,1100,0.2,0.3,9.7,0.02,0.03,0.04,0.41,-0.21,-0.81,1,0,0,0\n"));
    ASSERT_TRUE(e) << e.error().message;
    EXPECT_DOUBLE_EQ(e->updateRateHz, 100.0);
    ASSERT_EQ(e->samples.size(), 2U);
    EXPECT_TRUE(e->hasMagnetometer);
    EXPECT_DOUBLE_EQ(e->samples[1].accMPerS2.z(), 9.7);
    EXPECT_DOUBLE_EQ(e->samples[1].gyrRadPerS.x(), 0.02);
    EXPECT_DOUBLE_EQ(e->samples[0].magMicroT.y(), -0.2); // still in units of the local field
    EXPECT_EQ(e->droppedPackets, 0U);
}

TEST(XsensImport, UnwrapsThePacketCounterAndCountsDropouts) {
    // 65534, 65535, (0 missing), 1, 2: one packet lost across the wrap.
    const Result<XsensExport> e = parseXsens(exportText("65534,,0,0,9.81,0,0,0,1,0,0,,,,\n"
                                                        "65535,,0,0,9.81,0,0,0,1,0,0,,,,\n"
                                                        "1,,0,0,9.81,0,0,0,1,0,0,,,,\n"
                                                        "2,,0,0,9.81,0,0,0,1,0,0,,,,\n"));
    ASSERT_TRUE(e) << e.error().message;
    ASSERT_EQ(e->packetCounters.size(), 4U);
    EXPECT_EQ(e->packetCounters[2], 65537);
    EXPECT_EQ(e->droppedPackets, 1U);
}

TEST(XsensImport, EmptyMagHoldsTheLastReadingAndEmptyInertialRowsAreSkipped) {
    const Result<XsensExport> e = parseXsens(exportText("10,,0,0,9.81,0,0,0,0.5,0.1,-0.8,,,,\n"
                                                        "11,,0,0,9.81,0,0,0,,,,,,,\n"
                                                        "12,,,,,,,,0.5,0.1,-0.8,,,,\n"
                                                        "13,,1,0,9.81,0,0,0,0.6,0.1,-0.8,,,,\n"));
    ASSERT_TRUE(e) << e.error().message;
    ASSERT_EQ(e->samples.size(), 3U);
    EXPECT_DOUBLE_EQ(e->samples[1].magMicroT.x(), 0.5);
    EXPECT_EQ(e->skippedRows, 1U);
    EXPECT_EQ(e->packetCounters[2], 13);
}

TEST(XsensImport, BadInputNamesTheFileAndLine) {
    const std::string bad = exportText("10,,0,0,9.81,0,0,0,1,0,0,,,,\n"
                                       "11,,0,abc,9.81,0,0,0,1,0,0,,,,\n");
    const Result<XsensExport> e = parseXsens(bad);
    ASSERT_FALSE(e);
    // Four header lines, the column line, then the rows: the bad row is line 7.
    EXPECT_NE(e.error().message.find("thigh.txt line 7"), std::string::npos) << e.error().message;
    EXPECT_NE(e.error().message.find("Acc_Y"), std::string::npos) << e.error().message;

    const Result<XsensExport> repeated = parseXsens(exportText("10,,0,0,9.81,0,0,0,1,0,0,,,,\n"
                                                               "10,,0,0,9.81,0,0,0,1,0,0,,,,\n"));
    ASSERT_FALSE(repeated);
    EXPECT_NE(repeated.error().message.find("line 7"), std::string::npos);

    std::istringstream noColumns("// Update Rate: 100.0Hz\n");
    EXPECT_FALSE(readXsensExport(noColumns, "x.txt"));
    std::istringstream noGyro("// x\nPacketCounter,Acc_X,Acc_Y,Acc_Z\n1,0,0,9.8\n");
    const Result<XsensExport> missing = readXsensExport(noGyro, "x.txt");
    ASSERT_FALSE(missing);
    EXPECT_NE(missing.error().message.find("Gyr_X"), std::string::npos);
    const Result<XsensExport> counter = parseXsens(exportText("70000,,0,0,9.81,0,0,0,1,0,0,,,,\n"));
    ASSERT_FALSE(counter);
    EXPECT_NE(counter.error().message.find("PacketCounter"), std::string::npos);
}

TEST(XsensImport, CombinesSensorsOnOneTimeBaseWithTheFieldScaled) {
    const Result<XsensExport> a = parseXsens(exportText("5,,0,0,9.81,0,0,0,0.4,0.1,-0.9,,,,\n"
                                                        "6,,0,0,9.81,0,0,0,0.4,0.1,-0.9,,,,\n"
                                                        "8,,0,0,9.81,0,0,0,0.4,0.1,-0.9,,,,\n"));
    const Result<XsensExport> b = parseXsens(exportText("6,,0,0,9.81,0,0,0,0.4,0.1,-0.9,,,,\n"
                                                        "7,,0,0,9.81,0,0,0,0.4,0.1,-0.9,,,,\n"
                                                        "8,,0,0,9.81,0,0,0,0.4,0.1,-0.9,,,,\n"));
    ASSERT_TRUE(a && b);
    XsensImportParams params;
    params.localFieldMicroT = 48.0;
    const Result<RawRecording> raw =
        combineXsensExports({{Segment::ThighR, *a}, {Segment::ShankR, *b}}, params);
    ASSERT_TRUE(raw) << raw.error().message;
    EXPECT_DOUBLE_EQ(raw->sampleRateHz, 100.0);
    ASSERT_EQ(raw->nodes.size(), 2U);
    EXPECT_EQ(raw->nodes[1].segment, Segment::ShankR);
    ASSERT_EQ(raw->samples.size(), 6U);
    // Counter 5 is time 0; the shank's first sample (counter 6) is at 0.01 s; packet 7 of the
    // thigh is missing (no sample invented).
    EXPECT_NEAR(raw->samples.front().sample.timeS, 0.0, 1e-9);
    std::size_t thighRows = 0;
    for (const NodeSample& s : raw->samples) {
        thighRows += s.nodeId == 1 ? 1U : 0U;
        if (s.nodeId == 2 && std::abs(s.sample.timeS - 0.01) < 1e-6) {
            EXPECT_NEAR(s.sample.magMicroT.x(), 0.4 * 48.0, 1e-3);
        }
    }
    EXPECT_EQ(thighRows, 3U);

    EXPECT_FALSE(combineXsensExports({{Segment::ThighR, *a}, {Segment::ThighR, *b}}));
    XsensImportParams outside;
    outside.phases.push_back({0.0, 5.0, RawPhaseKind::NPose, std::nullopt});
    const Result<RawRecording> refused =
        combineXsensExports({{Segment::ThighR, *a}, {Segment::ShankR, *b}}, outside);
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().message.find("outside the recording"), std::string::npos)
        << refused.error().message;
}

} // namespace
} // namespace rehab::motion
