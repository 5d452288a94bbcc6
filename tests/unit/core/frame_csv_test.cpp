#include "core/frame_csv.h"

#include <gtest/gtest.h>

#include <sstream>

namespace smc::core {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

TEST(FrameCsv, HeaderStartsWithTheFixedCoreColumnsOfDesignSection4) {
  const std::vector<std::string>& columns = frame_csv_columns();
  ASSERT_GT(columns.size(), 5u + 13u * 6u + 6u);
  EXPECT_EQ(columns[0], "frame");
  EXPECT_EQ(columns[4], "direction");
  EXPECT_EQ(columns[5], "head_u");
  EXPECT_EQ(columns[10], "head_conf");
  EXPECT_EQ(columns[5 + 12 * 6], "hand_right_u");
  const std::size_t metrics = 5 + 13 * 6;
  EXPECT_EQ(columns[metrics], "com_x");
  EXPECT_EQ(columns[metrics + 3], "speed_mps");
  EXPECT_EQ(columns[metrics + 5], "cyclic_area_px");
  EXPECT_EQ(frame_csv_header().find('#'), std::string::npos);
}

TEST(FrameCsv, RowHasOneCellPerColumnAndLeavesUnestimatedJointsEmpty) {
  FrameResult frame;
  frame.index = 7;
  frame.time_s = 0.2333;
  PersonResult person;
  person.direction = Direction::kRightToLeft;
  person.skeleton.model_level = 3;
  KeypointEstimate& head = person.skeleton[Keypoint::kHead];
  head.found = true;
  head.pixel = {101.5, 40.25};
  head.position_m = {0.1, -0.6, 3.5};
  head.depth = DepthSource::kRoiAverage;
  head.confidence = 0.8;
  person.metrics.speed_mps = 1.25;
  frame.people.push_back(person);
  std::string out;
  append_frame_csv_rows(frame, out);
  ASSERT_FALSE(out.empty());
  ASSERT_EQ(out.back(), '\n');
  const std::vector<std::string> cells = split(out.substr(0, out.size() - 1));
  ASSERT_EQ(cells.size(), frame_csv_columns().size());
  EXPECT_EQ(cells[0], "7");
  EXPECT_EQ(cells[3], "3");
  EXPECT_EQ(cells[4], "right_to_left");
  EXPECT_EQ(cells[5], "101.50");
  EXPECT_EQ(cells[9], "3.5000");
  EXPECT_EQ(cells[10], "0.800");
  EXPECT_EQ(cells[11], "");  // neck not estimated here
  EXPECT_EQ(cells[5 + 13 * 6 + 3], "1.2500");
  EXPECT_EQ(cells[5 + 13 * 6 + 4], "");  // acceleration not known yet
}

TEST(FrameCsv, FrameWithoutPeopleWritesNoRow) {
  std::string out;
  append_frame_csv_rows(FrameResult{}, out);
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace smc::core
