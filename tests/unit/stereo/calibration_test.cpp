#include "stereo/calibration.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "core/check.h"
#include "unit/stereo/test_rig.h"

namespace smc::stereo {
namespace {

using ::testing::HasSubstr;

class CalibrationFile : public ::testing::Test {
 protected:
  std::filesystem::path path_ =
      std::filesystem::temp_directory_path() /
      ("smc_calibration_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
       ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yml");
  void TearDown() override { std::filesystem::remove(path_); }

  std::string load_error() {
    try {
      load_calibration(path_);
    } catch (const core::InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(CalibrationFile, RoundTripsEveryField) {
  StereoCalibration c = testing::make_test_calibration();
  c.rms_px = 0.21;
  save_calibration(c, path_);
  const StereoCalibration loaded = load_calibration(path_);
  EXPECT_EQ(loaded.image_size, c.image_size);
  EXPECT_EQ(cv::norm(loaded.K1 - c.K1), 0.0);
  EXPECT_EQ(cv::norm(loaded.T - c.T), 0.0);
  EXPECT_DOUBLE_EQ(loaded.baseline_m(), 0.12);
  EXPECT_DOUBLE_EQ(loaded.rms_px, 0.21);
  EXPECT_LT(loaded.epipolar_error_px, 0.0);
}

TEST_F(CalibrationFile, MissingFileNamesThePath) {
  EXPECT_THAT(load_error(), HasSubstr(path_.string() + ": calibration file not found"));
}

TEST_F(CalibrationFile, MalformedYamlIsAnInputError) {
  std::ofstream(path_) << "%YAML:1.0\nK1: [unclosed\n";
  EXPECT_THAT(load_error(), HasSubstr(path_.string()));
}

TEST_F(CalibrationFile, WrongShapeNamesTheField) {
  StereoCalibration c = testing::make_test_calibration();
  c.K2 = cv::Mat::eye(3, 2, CV_64F);
  save_calibration(c, path_);
  EXPECT_THAT(load_error(), HasSubstr("K2 must be 3x3, got 3x2"));
}

TEST_F(CalibrationFile, MissingImageSizeIsReported) {
  std::ofstream(path_) << "%YAML:1.0\n---\nfoo: 1\n";
  EXPECT_THAT(load_error(), HasSubstr("image_size is missing"));
}

TEST(CalibrationValidation, NamesEveryBrokenInvariant) {
  StereoCalibration c = testing::make_test_calibration();
  c.K1.at<double>(0, 0) = -5;
  c.T = (cv::Mat_<double>(3, 1) << 0, 0, 0);
  c.R = cv::Mat::eye(3, 3, CV_64F) * 2.0;
  const std::vector<std::string> errors = validation_errors(c);
  EXPECT_THAT(errors, ::testing::Contains(HasSubstr("K1 focal lengths must be positive, got fx=-5")));
  EXPECT_THAT(errors, ::testing::Contains(HasSubstr("T must give a baseline > 0 m")));
  EXPECT_THAT(errors, ::testing::Contains(HasSubstr("R must be a rotation matrix")));
}

TEST(CalibrationValidation, BaselineInMillimetresIsCaught) {
  StereoCalibration c = testing::make_test_calibration();
  c.T = (cv::Mat_<double>(3, 1) << -120, 0, 0);
  EXPECT_THAT(validation_errors(c), ::testing::Contains(HasSubstr("millimetres given?")));
}

TEST(CalibrationValidation, ValidRigHasNoErrors) {
  EXPECT_TRUE(validation_errors(testing::make_test_calibration()).empty());
}

}  // namespace
}  // namespace smc::stereo
