// Issue 7 on the bundled recording: region-of-interest stereo gives the same results as full-frame stereo while
// matching a fraction of the image; a requested full-frame disparity (the disparity preview) comes on that frame
// only; and a smaller processing size reports in the camera's pixels, close to the full-size results.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <vector>

#include "capture/recording_format.h"
#include "capture/recording_source.h"
#include "core/check.h"
#include "pipeline/frame_pipeline.h"
#include "stereo/calibration.h"

namespace smc::pipeline {
namespace {

const std::filesystem::path kRecording = std::filesystem::path(SMC_TEST_DATA_DIR) / "sample";
constexpr int kFrames = 150;

std::vector<core::StereoFrame> load_frames(cv::Size decode_size = {}) {
  capture::RecordingSource source(kRecording, {capture::DecodeMode::kGray, false, decode_size});
  std::vector<core::StereoFrame> frames;
  while (static_cast<int>(frames.size()) < kFrames) {
    std::optional<core::StereoFrame> frame = source.next();
    if (!frame) break;
    frame->left = frame->left.clone();
    frame->right = frame->right.clone();
    frames.push_back(std::move(*frame));
  }
  return frames;
}

stereo::StereoCalibration calibration() {
  return stereo::load_calibration(capture::RecordingPaths{kRecording}.calibration());
}

std::vector<core::FrameResult> run(const Config& config, const std::vector<core::StereoFrame>& frames,
                                   std::vector<double>* stereo_fraction = nullptr) {
  FramePipeline pipeline(config, calibration());
  std::vector<core::FrameResult> results;
  for (const core::StereoFrame& frame : frames) {
    for (core::FrameResult& result : pipeline.process(frame)) results.push_back(std::move(result));
    if (stereo_fraction != nullptr) stereo_fraction->push_back(pipeline.last_times().stereo_fraction);
  }
  if (std::optional<core::FrameResult> held = pipeline.flush()) results.push_back(std::move(*held));
  return results;
}

TEST(RegionStereo, SearchWindowRegionsGiveTheResultsOfFullFrameStereo) {
  const std::vector<core::StereoFrame> frames = load_frames();
  ASSERT_EQ(static_cast<int>(frames.size()), kFrames);
  Config full_config;
  full_config.stereo.region_of_interest = false;
  const std::vector<core::FrameResult> full = run(full_config, frames);
  Config window_config;
  window_config.stereo.roi_search_window = true;
  std::vector<double> fraction;
  const std::vector<core::FrameResult> regions = run(window_config, frames, &fraction);
  int people = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    ASSERT_EQ(full[i].people.size(), regions[i].people.size()) << "frame " << i;
    for (std::size_t p = 0; p < full[i].people.size(); ++p) {
      ++people;
      const core::PersonResult &a = full[i].people[p], &b = regions[i].people[p];
      EXPECT_EQ(a.bbox_px, b.bbox_px) << "frame " << i;
      EXPECT_EQ(a.mask_area_px, b.mask_area_px) << "frame " << i;
      EXPECT_EQ(a.skeleton.model_level, b.skeleton.model_level) << "frame " << i;
      for (std::size_t k = 0; k < a.skeleton.points.size(); ++k) {
        EXPECT_EQ(a.skeleton.points[k].found, b.skeleton.points[k].found) << "frame " << i << " joint " << k;
        EXPECT_EQ(a.skeleton.points[k].pixel, b.skeleton.points[k].pixel) << "frame " << i << " joint " << k;
        EXPECT_EQ(a.skeleton.points[k].position_m, b.skeleton.points[k].position_m) << "frame " << i << " joint " << k;
      }
    }
  }
  EXPECT_GT(people, kFrames / 2);  // the recording's person is found: the comparison is not vacuous
  std::sort(fraction.begin(), fraction.end());
  EXPECT_LT(fraction[fraction.size() / 2], 1.0);  // most frames match less than the whole image
}

TEST(RegionStereo, TightRegionsMatchLessAndFindThePersonAsOften) {
  const std::vector<core::StereoFrame> frames = load_frames();
  Config full_config;
  full_config.stereo.region_of_interest = false;
  const std::vector<core::FrameResult> full = run(full_config, frames);
  std::vector<double> fraction;
  const std::vector<core::FrameResult> tight = run(Config{}, frames, &fraction);
  int found_full = 0, found_tight = 0;
  double waist_error = 0;
  int compared = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    found_full += full[i].people.empty() ? 0 : 1;
    found_tight += tight[i].people.empty() ? 0 : 1;
    if (full[i].people.empty() || tight[i].people.empty()) continue;
    const core::KeypointEstimate &a = full[i].people[0].skeleton[core::Keypoint::kWaist],
                                 &b = tight[i].people[0].skeleton[core::Keypoint::kWaist];
    if (!a.found || !b.found) continue;
    waist_error += cv::norm(a.pixel - b.pixel);
    ++compared;
  }
  EXPECT_EQ(found_tight, found_full);
  ASSERT_GT(compared, kFrames / 2);
  EXPECT_LT(waist_error / compared, 0.5);
  std::sort(fraction.begin(), fraction.end());
  EXPECT_LT(fraction[fraction.size() / 2], 0.6);
}

TEST(RegionStereo, FullDisparityComesOnTheRequestedFrameOnly) {
  const std::vector<core::StereoFrame> frames = load_frames();
  FramePipeline pipeline(Config{}, calibration());
  for (int i = 0; i < 20; ++i) pipeline.process(frames[static_cast<std::size_t>(i)]);
  EXPECT_FALSE(pipeline.artifacts().full_disparity);
  pipeline.request_full_disparity();
  pipeline.process(frames[20]);
  EXPECT_TRUE(pipeline.artifacts().full_disparity);
  EXPECT_DOUBLE_EQ(pipeline.last_times().stereo_fraction, 1.0);
  pipeline.process(frames[21]);
  EXPECT_FALSE(pipeline.artifacts().full_disparity);
}

TEST(ProcessSize, HalfSizeReportsInCameraPixelsNearTheFullSizeResults) {
  const std::vector<core::StereoFrame> frames = load_frames();
  const cv::Size camera = frames.front().left.size();
  const std::vector<core::FrameResult> full = run(Config{}, frames);
  Config half_config;
  half_config.stereo.process_width = camera.width / 2;
  half_config.stereo.process_height = camera.height / 2;
  // Camera-size frames resampled by the pipeline, and frames decoded at half scale by the source: both work.
  for (const std::vector<core::StereoFrame>& input : {frames, load_frames({camera.width / 2, camera.height / 2})}) {
    const std::vector<core::FrameResult> half = run(half_config, input);
    int compared = 0;
    double error_sum = 0;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      if (full[i].people.empty() || half[i].people.empty()) continue;
      const core::KeypointEstimate &a = full[i].people[0].skeleton[core::Keypoint::kWaist],
                                   &b = half[i].people[0].skeleton[core::Keypoint::kWaist];
      if (!a.found || !b.found) continue;
      error_sum += cv::norm(a.pixel - b.pixel);
      ++compared;
    }
    ASSERT_GT(compared, kFrames / 2);
    // Camera pixels: processing pixels would be off by half the coordinates (~80 px here). The rest is the
    // segmentation at 160x120 (the silhouette reaches lower: its 3D agrees with its pixels).
    EXPECT_LT(error_sum / compared, 12.0);
  }
}

TEST(ProcessSize, RefusesALargerOrDistortedProcessingSize) {
  Config config;
  const auto build = [&config] { const FramePipeline pipeline(config, calibration()); };
  config.stereo.process_width = 640;
  config.stereo.process_height = 480;
  EXPECT_THROW(build(), core::InputError);
  config.stereo.process_width = 160;
  config.stereo.process_height = 60;
  EXPECT_THROW(build(), core::InputError);
  config.stereo.process_width = 10;
  config.stereo.process_height = 10;
  const std::vector<std::string> errors = config.validate();
  ASSERT_FALSE(errors.empty());
  EXPECT_NE(errors.front().find("stereo.process_width"), std::string::npos) << errors.front();
}

// A session replayed from its raw recording must give the live CSV: after reset() the pipeline forgets every
// earlier frame (differencing, tracks, sides, frame quality, metrics) and runs as a fresh one.
TEST(FramePipelineReset, ForgetsEarlierFramesEntirely) {
  const std::vector<core::StereoFrame> frames = load_frames();
  ASSERT_EQ(static_cast<int>(frames.size()), kFrames);
  const std::vector<core::StereoFrame> tail(frames.begin() + kFrames / 2, frames.end());
  const std::vector<core::FrameResult> fresh = run(Config{}, tail);
  FramePipeline pipeline(Config{}, calibration());
  for (int i = 0; i < kFrames / 2; ++i) pipeline.process(frames[static_cast<std::size_t>(i)]);
  pipeline.reset();
  int compared = 0;
  std::vector<core::FrameResult> replayed_results;
  for (const core::StereoFrame& frame : tail) {
    for (core::FrameResult& result : pipeline.process(frame)) replayed_results.push_back(std::move(result));
  }
  ASSERT_EQ(replayed_results.size(), fresh.size());
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    const core::FrameResult& replayed = replayed_results[i];
    ASSERT_EQ(replayed.people.size(), fresh[i].people.size()) << "frame " << tail[i].index;
    for (std::size_t p = 0; p < replayed.people.size(); ++p) {
      const core::Skeleton& a = replayed.people[p].skeleton;
      const core::Skeleton& b = fresh[i].people[p].skeleton;
      EXPECT_EQ(std::isnan(a.quality), std::isnan(b.quality));
      if (!std::isnan(a.quality)) {
        EXPECT_DOUBLE_EQ(a.quality, b.quality) << "frame " << tail[i].index;
      }
      for (const core::Keypoint k : core::keypoints_of_level(6)) {
        EXPECT_EQ(a[k].found, b[k].found) << core::name_of(k);
        EXPECT_DOUBLE_EQ(a[k].confidence, b[k].confidence) << core::name_of(k) << " frame " << tail[i].index;
        EXPECT_DOUBLE_EQ(a[k].position_m.x, b[k].position_m.x) << core::name_of(k);
      }
      EXPECT_EQ(std::isnan(replayed.people[p].metrics.speed_mps), std::isnan(fresh[i].people[p].metrics.speed_mps));
      ++compared;
    }
  }
  EXPECT_GT(compared, kFrames / 4);
}

}  // namespace
}  // namespace smc::pipeline
