#include "stereo/matcher.h"

#include "core/check.h"

namespace smc::stereo {

Matcher::Matcher(const StereoOptions& options) : options_(options) {
  if (options.matcher == MatcherKind::kBlockMatching) {
    cv::Ptr<cv::StereoBM> bm = cv::StereoBM::create(options.num_disparities, options.block_size);
    bm->setPreFilterType(cv::StereoBM::PREFILTER_NORMALIZED_RESPONSE);
    bm->setPreFilterSize(9);
    bm->setPreFilterCap(options.prefilter_cap);
    bm->setMinDisparity(options.min_disparity);
    bm->setTextureThreshold(options.texture_threshold);
    bm->setUniquenessRatio(options.uniqueness_ratio);
    bm->setSpeckleWindowSize(options.speckle_window_size);
    bm->setSpeckleRange(options.speckle_range * kDisparityScale);
    bm->setDisp12MaxDiff(-1);
    matcher_ = bm;
  } else {
    const int channels = 1;
    const int p1 = 8 * channels * options.block_size * options.block_size;
    cv::Ptr<cv::StereoSGBM> sgbm =
        cv::StereoSGBM::create(options.min_disparity, options.num_disparities, options.block_size, p1, 4 * p1, -1,
                               options.prefilter_cap, options.uniqueness_ratio, options.speckle_window_size,
                               options.speckle_range * kDisparityScale, cv::StereoSGBM::MODE_SGBM);
    matcher_ = sgbm;
  }
}

void Matcher::compute(const cv::Mat& left, const cv::Mat& right, cv::Mat& disparity16) const {
  SMC_CHECK(left.type() == CV_8UC1 && right.type() == CV_8UC1, "grey 8-bit images expected");
  SMC_CHECK(left.size() == right.size(), left.size() << " vs " << right.size());
  matcher_->compute(left, right, disparity16);
}

}  // namespace smc::stereo
