#include "capture/groundtruth.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/check.h"

namespace smc::capture {
namespace {

using ::testing::HasSubstr;

class GroundTruthFile : public ::testing::Test {
 protected:
  std::filesystem::path path_ =
      std::filesystem::temp_directory_path() /
      ("smc_groundtruth_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".csv");
  void TearDown() override { std::filesystem::remove(path_); }

  static GroundTruthRow make_row(std::int64_t frame) {
    GroundTruthRow row;
    row.frame = frame;
    row.time_s = static_cast<double>(frame) / 30.0;
    for (int j = 0; j < core::kJointCount; ++j) {
      GroundTruthJoint& joint = row.joints[static_cast<std::size_t>(j)];
      joint.pixel = {100.125 + j, 50.5 - j};
      joint.position_m = {-0.5 + 0.01 * j, 0.2 * j - 1.0, 3.5 + 0.001 * frame};
      joint.visible = (j + frame) % 3 != 0;
    }
    return row;
  }

  void write_rows(int count) {
    GroundTruthWriter writer(path_);
    for (int i = 0; i < count; ++i) writer.write(make_row(i));
    writer.finish();
  }

  std::vector<std::string> lines() const {
    std::ifstream in(path_);
    std::vector<std::string> result;
    std::string line;
    while (std::getline(in, line)) result.push_back(line);
    return result;
  }

  void write_lines(const std::vector<std::string>& content) const {
    std::ofstream out(path_);
    for (const std::string& line : content) out << line << "\n";
  }

  std::string load_error() const {
    try {
      load_groundtruth(path_);
    } catch (const core::InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST(GroundTruthFormat, HeaderHasFrameTimePersonThenSixColumnsPerJoint) {
  const std::string header = groundtruth_header();
  EXPECT_EQ(header.rfind("frame,time_s,person,head_u,head_v,head_x,head_y,head_z,head_visible,neck_u,", 0), 0u);
  EXPECT_THAT(header, ::testing::EndsWith("hand_right_x,hand_right_y,hand_right_z,hand_right_visible"));
  EXPECT_EQ(groundtruth_columns().size(), static_cast<std::size_t>(kGroundTruthColumnCount));
  EXPECT_EQ(kGroundTruthColumnCount, 81);
}

TEST(GroundTruthFormat, RowsUseFixedPointFormatting) {
  GroundTruthRow row;
  row.frame = 7;
  row.time_s = 7.0 / 30.0;
  row[core::Keypoint::kHead] = {{12.34567, 8.0}, {0.123456, -1.0, 3.5}, true};
  const std::string line = format_groundtruth_row(row);
  EXPECT_EQ(line.rfind("7,0.233333,0,12.346,8.000,0.1235,-1.0000,3.5000,1,", 0), 0u) << line;
}

TEST_F(GroundTruthFile, RoundTripsEveryCell) {
  write_rows(4);
  const std::vector<GroundTruthRow> rows = load_groundtruth(path_);
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const GroundTruthRow expected = make_row(static_cast<std::int64_t>(i));
    EXPECT_EQ(rows[i].frame, expected.frame);
    EXPECT_EQ(rows[i].person, 0);
    EXPECT_NEAR(rows[i].time_s, expected.time_s, 1e-6);
    for (std::size_t j = 0; j < rows[i].joints.size(); ++j) {
      EXPECT_NEAR(rows[i].joints[j].pixel.x, expected.joints[j].pixel.x, 5e-4);
      EXPECT_NEAR(rows[i].joints[j].pixel.y, expected.joints[j].pixel.y, 5e-4);
      EXPECT_NEAR(rows[i].joints[j].position_m.z, expected.joints[j].position_m.z, 5e-5);
      EXPECT_EQ(rows[i].joints[j].visible, expected.joints[j].visible);
    }
  }
  EXPECT_EQ(lines().front(), groundtruth_header());
}

TEST_F(GroundTruthFile, RejectsAWrongHeaderNamingTheColumn) {
  write_rows(1);
  std::vector<std::string> content = lines();
  content[0].replace(content[0].find("head_v"), 6, "head_w");
  write_lines(content);
  const std::string error = load_error();
  EXPECT_THAT(error, HasSubstr(path_.string() + ":1:"));
  EXPECT_THAT(error, HasSubstr("header column 5 must be head_v"));
  EXPECT_THAT(error, HasSubstr("head_w"));
}

TEST_F(GroundTruthFile, RejectsAMalformedCellNamingLineAndColumn) {
  write_rows(3);
  std::vector<std::string> content = lines();
  // Line 3 (the second row): replace the knee_left_x cell.
  std::vector<std::string> cells;
  std::stringstream row(content[2]);
  for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
  const std::vector<std::string> columns = groundtruth_columns();
  const auto column =
      static_cast<std::size_t>(std::find(columns.begin(), columns.end(), "knee_left_x") - columns.begin());
  cells[column] = "1.2.3";
  std::string rebuilt;
  for (const std::string& cell : cells) rebuilt += (rebuilt.empty() ? "" : ",") + cell;
  content[2] = rebuilt;
  write_lines(content);
  const std::string error = load_error();
  EXPECT_THAT(error, HasSubstr(path_.string() + ":3: knee_left_x must be a finite number, got \"1.2.3\""));
}

TEST_F(GroundTruthFile, RejectsBadVisibilityMissingColumnsAndDecreasingFrames) {
  write_rows(2);
  std::vector<std::string> content = lines();
  std::string bad_visible = content[1];
  bad_visible.back() = '2';  // hand_right_visible must be 0 or 1
  write_lines({content[0], bad_visible});
  EXPECT_THAT(load_error(), HasSubstr(":2: hand_right_visible must be in [0, 1], got \"2\""));

  std::string truncated = content[1].substr(0, content[1].rfind(','));
  write_lines({content[0], truncated});
  EXPECT_THAT(load_error(), HasSubstr(":2: hand_right_visible is missing (80 of 81 columns)"));

  write_lines({content[0], content[1] + ",9"});
  EXPECT_THAT(load_error(), HasSubstr(":2: unexpected column 82"));

  write_lines({content[0], content[2], content[1]});
  EXPECT_THAT(load_error(), HasSubstr(":3: frame must not decrease"));
}

TEST_F(GroundTruthFile, MissingAndEmptyFilesAreInputErrors) {
  EXPECT_THAT(load_error(), HasSubstr("not found"));
  write_lines({});
  EXPECT_THAT(load_error(), HasSubstr(":1: the header is missing"));
}

}  // namespace
}  // namespace smc::capture
