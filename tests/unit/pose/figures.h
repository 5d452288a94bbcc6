// Hand-drawn silhouettes for the pose tests: a stick figure (ellipse head, rectangle torso, two slanted legs
// ending in flat feet), an inverted V with pointed tips, a disc and a horizontal bar. Coordinates are those of
// a 320x240 image, where a person 3.5 m from the rig is about 130-160 px tall.
#pragma once

#include <opencv2/imgproc.hpp>

#include <vector>

namespace smc::test {

inline const cv::Size kImageSize(320, 240);

struct StickFigure {
  cv::Point head_centre{160, 50};
  cv::Size head_axes{9, 12};              // head rows 38..62
  cv::Rect torso{148, 62, 25, 70};        // rows 62..131, columns 148..172
  cv::Point left_foot_centre{135, 199};   // bottom centre of the image-left leg
  cv::Point right_foot_centre{185, 199};  // bottom centre of the image-right leg
  int leg_half_width = 4;
  int top() const { return head_centre.y - head_axes.height; }
};

// Draws the figure shifted down by dy (so that its legs can leave the image); returns the mask.
inline cv::Mat draw_stick_figure(const StickFigure& f = {}, int dy = 0) {
  cv::Mat mask = cv::Mat::zeros(kImageSize, CV_8UC1);
  const cv::Point shift(0, dy);
  cv::ellipse(mask, f.head_centre + shift, f.head_axes, 0, 0, 360, cv::Scalar(255), cv::FILLED);
  cv::rectangle(mask, f.torso + shift, cv::Scalar(255), cv::FILLED);
  const int hip_y = f.torso.y + f.torso.height - 1;
  for (const cv::Point& foot : {f.left_foot_centre, f.right_foot_centre}) {
    const int hip_x = foot.x < 160 ? 153 : 167;
    const std::vector<cv::Point> leg = {{hip_x - f.leg_half_width, hip_y},
                                        {hip_x + f.leg_half_width, hip_y},
                                        {foot.x + f.leg_half_width, foot.y},
                                        {foot.x - f.leg_half_width, foot.y}};
    std::vector<cv::Point> shifted;
    for (const cv::Point& p : leg) shifted.push_back(p + shift);
    cv::fillConvexPoly(mask, shifted, cv::Scalar(255));
  }
  return mask;
}

// Two triangles from a common apex (rows 60..) to pointed tips at tip_left and tip_right.
inline cv::Mat draw_inverted_v(cv::Point tip_left = {125, 200}, cv::Point tip_right = {195, 200}) {
  cv::Mat mask = cv::Mat::zeros(kImageSize, CV_8UC1);
  cv::fillConvexPoly(mask, std::vector<cv::Point>{{150, 60}, {166, 60}, tip_left}, cv::Scalar(255));
  cv::fillConvexPoly(mask, std::vector<cv::Point>{{154, 60}, {170, 60}, tip_right}, cv::Scalar(255));
  return mask;
}

inline cv::Mat draw_disc() {
  cv::Mat mask = cv::Mat::zeros(kImageSize, CV_8UC1);
  cv::circle(mask, {160, 120}, 40, cv::Scalar(255), cv::FILLED);
  return mask;
}

inline cv::Mat draw_horizontal_bar() {
  cv::Mat mask = cv::Mat::zeros(kImageSize, CV_8UC1);
  cv::rectangle(mask, cv::Rect(80, 110, 160, 24), cv::Scalar(255), cv::FILLED);
  return mask;
}

}  // namespace smc::test
