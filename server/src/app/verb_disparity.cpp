// `stereomocap disparity LEFT RIGHT [--calib FILE] [--out disparity.png] [--view V.png] [--matcher bm|sgbm]
//  [--num-disparities N]`: the stereo stage alone on one image pair.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <iostream>

#include "app/verbs.h"
#include "core/check.h"
#include "stereo/calibration.h"
#include "stereo/matcher.h"
#include "stereo/rectification.h"

namespace smc::app {
namespace {

struct DisparityArgs {
  std::filesystem::path left, right;
  std::optional<std::filesystem::path> calibration, view;
  std::filesystem::path out = "disparity.png";
  std::string matcher = "bm";
  int num_disparities = stereo::StereoOptions{}.num_disparities;
};

cv::Mat read_grey(const std::filesystem::path& path) {
  const cv::Mat image = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
  if (image.empty()) throw core::InputError(path.string() + ": cannot be read as an image");
  return image;
}

cv::Mat coloured_view(const cv::Mat& disparity16, int num_disparities) {
  cv::Mat scaled;
  disparity16.convertTo(scaled, CV_8U, 255.0 / (num_disparities * stereo::kDisparityScale));
  cv::Mat view;
  cv::applyColorMap(scaled, view, cv::COLORMAP_TURBO);
  view.setTo(cv::Scalar::all(0), disparity16 <= 0);
  return view;
}

void write_image(const std::filesystem::path& path, const cv::Mat& image) {
  if (!cv::imwrite(path.string(), image)) throw core::InputError(path.string() + ": cannot be written");
}

int run_disparity(const DisparityArgs& args) {
  stereo::StereoOptions options;
  options.matcher = stereo::matcher_kind_from_string(args.matcher);
  options.num_disparities = args.num_disparities;
  const std::vector<std::string> errors = options.validate();
  if (!errors.empty()) throw core::InputError(errors.front());
  cv::Mat left = read_grey(args.left), right = read_grey(args.right);
  if (left.size() != right.size()) {
    throw core::InputError(args.right.string() + ": size differs from " + args.left.string());
  }
  if (args.calibration) {
    const stereo::StereoCalibration calibration = stereo::load_calibration(*args.calibration);
    if (calibration.image_size != left.size()) {
      throw core::InputError(args.calibration->string() + ": image_size does not match " + args.left.string());
    }
    const stereo::Rectifier rectifier(calibration);
    cv::Mat left_rect, right_rect;
    rectifier.rectify(left, right, left_rect, right_rect);
    left = left_rect;
    right = right_rect;
  }
  cv::Mat disparity16;
  stereo::Matcher(options).compute(left, right, disparity16);
  cv::Mat out16;
  disparity16.convertTo(out16, CV_16U);  // negative (no disparity) saturates to 0
  write_image(args.out, out16);
  if (args.view) write_image(*args.view, coloured_view(disparity16, options.num_disparities));
  const double valid =
      static_cast<double>(cv::countNonZero(disparity16 > 0)) / static_cast<double>(disparity16.total());
  std::cout << "disparity " << disparity16.cols << "x" << disparity16.rows << " written to " << args.out.string()
            << " (16-bit, disparity x 16); " << 100.0 * valid << " % of pixels have a disparity\n";
  return 0;
}

}  // namespace

Verb add_disparity_verb(CLI::App& app) {
  auto args = std::make_shared<DisparityArgs>();
  CLI::App* command = app.add_subcommand("disparity", "Compute the disparity of one stereo pair");
  command->add_option("left", args->left, "Left image")->required()->check(CLI::ExistingFile);
  command->add_option("right", args->right, "Right image")->required()->check(CLI::ExistingFile);
  command->add_option("--calib", args->calibration, "calibration.yml: rectify first (else taken as rectified)")
      ->check(CLI::ExistingFile);
  command->add_option("--out", args->out, "16-bit PNG of disparity x 16, 0 where none")->capture_default_str();
  command->add_option("--view", args->view, "Coloured view of the disparity");
  command->add_option("--matcher", args->matcher, "bm (SAD block matching) or sgbm")
      ->capture_default_str()
      ->check(CLI::IsMember({"bm", "sgbm"}));
  command->add_option("--num-disparities", args->num_disparities, "Disparity range, a multiple of 16")
      ->capture_default_str();
  return {command, [args] { return run_disparity(*args); }};
}

}  // namespace smc::app
