// `stereomocap calibrate --left GLOB --right GLOB --board COLSxROWS --square METRES --out calibration.yml
//  [--json]`, or `calibrate --source SPEC ... [--pairs N]` to capture the pairs live (issue 5): chessboard
// calibration of the stereo rig into the calibration.yml of DESIGN section 3, with rms_px and
// epipolar_error_px; each rejected image is reported with the reason.
#include <glob.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <iostream>

#include "app/live_source.h"
#include "app/verbs.h"
#include "calibrate/chessboard.h"
#include "core/check.h"

namespace smc::app {
namespace {

struct CalibrateArgs {
  std::optional<std::string> left, right, source;
  std::string board;
  double square_m = 0.0;
  std::filesystem::path out;
  bool json = false;
  int pairs = 15;
  std::optional<std::filesystem::path> save_images;
  CameraFlags camera;
};

struct GlobDeleter {
  void operator()(glob_t* g) const {
    globfree(g);
    delete g;
  }
};

std::vector<std::string> expand(const std::string& pattern, const std::string& flag) {
  const std::unique_ptr<glob_t, GlobDeleter> result(new glob_t{});
  const int status = glob(pattern.c_str(), 0, nullptr, result.get());
  if (status == GLOB_NOMATCH) throw core::InputError(flag + " \"" + pattern + "\" matches no file");
  if (status != 0) throw core::InputError(flag + " \"" + pattern + "\" cannot be expanded");
  std::vector<std::string> files(result->gl_pathv, result->gl_pathv + result->gl_pathc);
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<calibrate::ImagePair> read_pairs(const CalibrateArgs& args) {
  const std::vector<std::string> left = expand(*args.left, "--left"), right = expand(*args.right, "--right");
  if (left.size() != right.size()) {
    throw core::InputError("--left matches " + std::to_string(left.size()) + " files but --right matches " +
                           std::to_string(right.size()) + "; pairs are taken in sorted order");
  }
  std::vector<calibrate::ImagePair> pairs;
  for (std::size_t i = 0; i < left.size(); ++i) {
    pairs.push_back(
        {left[i], right[i], cv::imread(left[i], cv::IMREAD_GRAYSCALE), cv::imread(right[i], cv::IMREAD_GRAYSCALE)});
  }
  return pairs;
}

cv::Mat grey(const cv::Mat& image) {
  if (image.channels() == 1) return image.clone();
  cv::Mat g;
  cv::cvtColor(image, g, cv::COLOR_BGR2GRAY);
  return g;
}

std::vector<calibrate::ImagePair> capture_pairs(const CalibrateArgs& args, cv::Size board) {
  CaptureSource opened = open_capture_source(*args.source, args.camera, {false, false, capture::ColorMode::kGray});
  calibrate::BoardCollector collector;
  std::vector<calibrate::ImagePair> pairs;
  std::cerr << "show the " << args.board << " board to both cameras and hold it still; " << args.pairs
            << " poses are kept\n";
  while (static_cast<int>(pairs.size()) < args.pairs) {
    const std::optional<core::StereoFrame> frame = opened.source->next();
    if (!frame) break;
    const cv::Mat left = grey(frame->left), right = grey(frame->right);
    if (!collector.offer(calibrate::find_corners(left, board), calibrate::find_corners(right, board))) continue;
    const std::string n = std::to_string(pairs.size() + 1);
    pairs.push_back({"left" + n, "right" + n, left, right});
    if (args.save_images) {
      std::filesystem::create_directories(*args.save_images);
      cv::imwrite((*args.save_images / ("left" + n + ".png")).string(), left);
      cv::imwrite((*args.save_images / ("right" + n + ".png")).string(), right);
    }
    std::cerr << "kept pose " << n << " of " << args.pairs << "\n";
  }
  return pairs;
}

int run_calibrate(const CalibrateArgs& args) {
  const bool from_files = args.left || args.right;
  if (from_files == args.source.has_value()) {
    throw core::InputError("give either --left and --right image globs, or --source SPEC to capture live");
  }
  if (from_files && (!args.left || !args.right)) throw core::InputError("--left and --right go together");
  if (!(args.square_m > 0 && args.square_m < 1)) {
    throw core::InputError("--square is the square's side in metres, in (0, 1), got " + std::to_string(args.square_m));
  }
  const calibrate::Board board{calibrate::parse_board_size(args.board), args.square_m};
  const std::vector<calibrate::ImagePair> pairs =
      from_files ? read_pairs(args) : capture_pairs(args, board.inner_corners);
  const calibrate::CalibrationReport report = calibrate::calibrate_stereo(pairs, board);
  const stereo::StereoCalibration& c = report.calibration;
  const std::vector<std::string> errors = stereo::validation_errors(c);
  if (!errors.empty()) throw core::InputError("the calibration is not usable: " + errors.front());
  stereo::save_calibration(c, args.out);
  if (args.json) {
    nlohmann::json rejected = nlohmann::json::array();
    for (const calibrate::Rejection& r : report.rejected)
      rejected.push_back({{"image", r.image}, {"reason", r.reason}});
    std::cout << nlohmann::json{{"images_used", report.images_used},
                                {"rms_px", c.rms_px},
                                {"epipolar_error_px", c.epipolar_error_px},
                                {"baseline_m", c.baseline_m()},
                                {"rejected", rejected}}
                     .dump()
              << "\n";
    return 0;
  }
  for (const calibrate::Rejection& r : report.rejected) std::cout << "rejected " << r.image << ": " << r.reason << "\n";
  std::cout << "calibrated from " << report.images_used << " of " << pairs.size() << " pairs: RMS " << c.rms_px
            << " px (left alone " << report.left_rms_px << ", right alone " << report.right_rms_px
            << "), epipolar error " << c.epipolar_error_px << " px, baseline " << c.baseline_m() << " m\n"
            << "wrote " << args.out.string() << "\n";
  return 0;
}

}  // namespace

Verb add_calibrate_verb(CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* command = app.add_subcommand("calibrate", "Calibrate the stereo camera from chessboard image pairs");
  command->add_option("--left", args->left, "Glob of the left images (quote it), paired in sorted order");
  command->add_option("--right", args->right, "Glob of the right images");
  command->add_option("--source", args->source, "Capture the pairs live from this source instead");
  command->add_option("--board", args->board, "Inner corners COLSxROWS, e.g. 9x6")->required();
  command->add_option("--square", args->square_m, "Side of one square in metres")->required();
  command->add_option("--out", args->out, "calibration.yml to write")->required();
  command->add_flag("--json", args->json, "Print {images_used, rms_px, epipolar_error_px, baseline_m, rejected}");
  command->add_option("--pairs", args->pairs, "--source: poses to capture")->check(CLI::Range(5, 100));
  command->add_option("--save-images", args->save_images, "--source: also save the kept pairs here");
  add_camera_flags(*command, args->camera, false);
  return {command, [args] { return run_calibrate(*args); }};
}

}  // namespace smc::app
