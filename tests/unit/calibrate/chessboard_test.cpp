// Stereo chessboard calibration (issue 5) on the real stereo pairs Debian's opencv-doc ships (left01..right14,
// no 10; 9x6 inner corners): RMS at most 0.5 px and epipolar error at most 0.3 px; the result passes the
// calibration validation and survives save/load; images without a board are rejected with the reason.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>

#include "calibrate/chessboard.h"
#include "core/check.h"

namespace smc::calibrate {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kData = "/usr/share/doc/opencv-doc/examples/data";

std::vector<ImagePair> opencv_doc_pairs() {
  std::vector<ImagePair> pairs;
  for (int i = 1; i <= 14; ++i) {
    if (i == 10) continue;
    char left[32], right[32];
    std::snprintf(left, sizeof left, "left%02d.jpg", i);
    std::snprintf(right, sizeof right, "right%02d.jpg", i);
    pairs.push_back({left, right, cv::imread((kData / left).string(), cv::IMREAD_GRAYSCALE),
                     cv::imread((kData / right).string(), cv::IMREAD_GRAYSCALE)});
  }
  return pairs;
}

class OpencvDocPairs : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(std::filesystem::exists(kData / "left01.jpg"))
        << kData << " is missing: install Debian's opencv-doc (deploy/install-deps.sh does)";
  }
};

TEST_F(OpencvDocPairs, CalibrationMeetsTheIssueBounds) {
  const CalibrationReport report = calibrate_stereo(opencv_doc_pairs(), {{9, 6}, 0.025});
  const stereo::StereoCalibration& c = report.calibration;
  std::cout << "images used " << report.images_used << ", rms " << c.rms_px << " px, epipolar " << c.epipolar_error_px
            << " px, baseline " << c.baseline_m() << " m, left rms " << report.left_rms_px << ", right rms "
            << report.right_rms_px << "\n";
  for (const Rejection& r : report.rejected) std::cout << "rejected " << r.image << ": " << r.reason << "\n";
  EXPECT_GE(report.images_used, 10);
  EXPECT_LE(c.rms_px, 0.5);
  EXPECT_GT(c.rms_px, 0.0);
  EXPECT_LE(c.epipolar_error_px, 0.3);
  EXPECT_GT(c.epipolar_error_px, 0.0);
  EXPECT_EQ(c.image_size, cv::Size(640, 480));
  EXPECT_THAT(stereo::validation_errors(c), ::testing::IsEmpty());
  // A horizontal rig: the right camera sits along x, about 3.3 squares away.
  EXPECT_GT(std::abs(c.T.at<double>(0)), 3 * std::abs(c.T.at<double>(1)));
  EXPECT_NEAR(c.baseline_m() / 0.025, 3.3, 0.6);

  const std::filesystem::path file = std::filesystem::temp_directory_path() / "smc_calibrate_test.yml";
  stereo::save_calibration(c, file);
  const stereo::StereoCalibration loaded = stereo::load_calibration(file);
  EXPECT_DOUBLE_EQ(loaded.rms_px, c.rms_px);
  EXPECT_DOUBLE_EQ(loaded.epipolar_error_px, c.epipolar_error_px);
  EXPECT_NEAR(loaded.baseline_m(), c.baseline_m(), 1e-12);
  std::filesystem::remove(file);
}

TEST_F(OpencvDocPairs, TheEpipolarErrorSeesABadRotation) {
  CalibrationReport report = calibrate_stereo(opencv_doc_pairs(), {{9, 6}, 0.025});
  std::vector<std::vector<cv::Point2f>> left, right;
  for (const ImagePair& pair : opencv_doc_pairs()) {
    const auto l = find_corners(pair.left, {9, 6}), r = find_corners(pair.right, {9, 6});
    if (l && r) {
      left.push_back(*l);
      right.push_back(*r);
    }
  }
  const double good = epipolar_error_px(report.calibration, left, right);
  EXPECT_NEAR(good, report.calibration.epipolar_error_px, 1e-9);
  cv::Mat tilt;
  cv::Rodrigues(cv::Vec3d(0.01, 0.0, 0.0), tilt);  // 0.6 degree about x: rows no longer line up
  report.calibration.R = tilt * report.calibration.R;
  EXPECT_GT(epipolar_error_px(report.calibration, left, right), 3 * good + 1.0);
}

TEST_F(OpencvDocPairs, ImagesWithoutTheBoardAreRejectedWithTheReason) {
  std::vector<ImagePair> pairs = opencv_doc_pairs();
  pairs[0].right = cv::Mat(480, 640, CV_8UC1, cv::Scalar(128));
  pairs[1].left = cv::Mat(240, 320, CV_8UC1, cv::Scalar(128));
  const CalibrationReport report = calibrate_stereo(pairs, {{9, 6}, 0.025});
  ASSERT_GE(report.rejected.size(), 2u);
  EXPECT_EQ(report.rejected[0].image, "right01.jpg");
  EXPECT_THAT(report.rejected[0].reason, HasSubstr("no 9x6 chessboard found"));
  EXPECT_EQ(report.rejected[1].image, "right02.jpg");
  EXPECT_THAT(report.rejected[1].reason, HasSubstr("320x240"));
  EXPECT_EQ(report.images_used + static_cast<int>(report.rejected.size()), 13);
}

TEST_F(OpencvDocPairs, TheWrongBoardSizeFindsTooFewPairs) {
  try {
    calibrate_stereo(opencv_doc_pairs(), {{7, 5}, 0.025});
    FAIL() << "calibrated with the wrong board";
  } catch (const core::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("show the 7x5 board in both images; at least 5 are needed"));
    EXPECT_THAT(e.what(), HasSubstr("left01.jpg"));
  }
}

TEST(BoardSpec, ParsesAndNamesTheFlag) {
  EXPECT_EQ(parse_board_size("9x6"), cv::Size(9, 6));
  EXPECT_THROW(parse_board_size("9by6"), core::InputError);
  EXPECT_THROW(parse_board_size("1x6"), core::InputError);
  try {
    parse_board_size("6x6");
  } catch (const core::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--board"));
  }
}

TEST(BoardCollector, KeepsAStillBoardOnceAndANewPoseAgain) {
  BoardCollector collector({3, 1.0, 25.0});
  std::vector<cv::Point2f> board;
  for (int i = 0; i < 12; ++i) board.emplace_back(100.0f + 10.0f * (i % 4), 100.0f + 10.0f * (i / 4));
  auto moved = [&](float dx) {
    std::vector<cv::Point2f> m = board;
    for (auto& p : m) p.x += dx;
    return m;
  };
  EXPECT_FALSE(collector.offer(board, std::nullopt)) << "seen by one eye only";
  EXPECT_FALSE(collector.offer(board, board));
  EXPECT_FALSE(collector.offer(moved(5), board)) << "moving";
  EXPECT_FALSE(collector.offer(moved(5.2f), board));
  EXPECT_TRUE(collector.offer(moved(5.3f), board)) << "still for three frames";
  EXPECT_FALSE(collector.offer(moved(5.3f), board));
  EXPECT_FALSE(collector.offer(moved(5.3f), board));
  EXPECT_FALSE(collector.offer(moved(5.3f), board)) << "the same pose is not kept twice";
  for (int i = 0; i < 3; ++i) collector.offer(moved(60), board);
  EXPECT_EQ(collector.kept(), 2);
}

}  // namespace
}  // namespace smc::calibrate
