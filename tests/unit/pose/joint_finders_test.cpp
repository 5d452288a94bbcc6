#include "pose/joint_finders.h"

#include <gtest/gtest.h>

#include "pose/moments.h"
#include "unit/pose/figures.h"

namespace smc::pose {
namespace {

// A dark-haired head below a light wall, its forehead lighter again 5 rows lower; the mask's top, fattened by
// stereo, lies 4 rows above the hair.
cv::Mat head_below_wall() {
  cv::Mat gray(120, 100, CV_8UC1, cv::Scalar(200));
  gray(cv::Rect(40, 50, 20, 70)).setTo(40);   // hair from row 50
  gray(cv::Rect(40, 55, 20, 65)).setTo(150);  // forehead from row 55
  return gray;
}

TEST(IntensityEdgeAlong, FindsTheOutermostStepInside) {
  const cv::Mat gray = head_below_wall();
  const std::optional<cv::Point2d> edge = intensity_edge_along(gray, {50, 46}, {0, 1}, 2, 7, 6.0);
  ASSERT_TRUE(edge);
  // The wall-to-hair step lies between rows 49 and 50; the hair-to-forehead step, as strong, is not taken.
  EXPECT_NEAR(edge->y, 49.5, 0.5);
  EXPECT_DOUBLE_EQ(edge->x, 50.0);
}

TEST(IntensityEdgeAlong, IsNoneWithoutAStepWithinReach) {
  const cv::Mat gray = head_below_wall();
  EXPECT_FALSE(intensity_edge_along(gray, {50, 30}, {0, 1}, 2, 7, 6.0));  // the wall only
  cv::Mat faint(120, 100, CV_8UC1, cv::Scalar(100));
  faint(cv::Rect(0, 50, 100, 70)).setTo(104);  // a step of 4 grey levels is texture
  EXPECT_FALSE(intensity_edge_along(faint, {50, 46}, {0, 1}, 2, 7, 6.0));
  EXPECT_FALSE(intensity_edge_along(gray, {50, 2}, {0, -1}, 2, 7, 6.0));  // leaving the image
}

TEST(FarthestLowerPixels, AreTheTipsOfAnInvertedV) {
  const cv::Point tip_left(125, 200), tip_right(195, 200);
  const cv::Mat mask = test::draw_inverted_v(tip_left, tip_right);
  const cv::Rect bbox = cv::boundingRect(mask);
  const BodyRegions regions = body_regions(mask, bbox);
  const auto feet = farthest_lower_pixels(mask, bbox, regions.whole.centroid, regions.split_row);  // eq. 3.8, 3.9
  ASSERT_TRUE(feet[0] && feet[1]);
  EXPECT_LE(cv::norm(cv::Point2d(*feet[0]) - cv::Point2d(tip_left)), 2.0) << *feet[0];
  EXPECT_LE(cv::norm(cv::Point2d(*feet[1]) - cv::Point2d(tip_right)), 2.0) << *feet[1];
}

TEST(FarthestLowerPixels, OnlyLookBelowTheCentreOfMass) {
  // A T: the bar's ends are the farthest pixels overall, but they lie above the centre of mass.
  cv::Mat mask = cv::Mat::zeros(test::kImageSize, CV_8UC1);
  cv::rectangle(mask, cv::Rect(40, 50, 240, 10), cv::Scalar(255), cv::FILLED);
  cv::rectangle(mask, cv::Rect(155, 60, 10, 100), cv::Scalar(255), cv::FILLED);
  const cv::Rect bbox = cv::boundingRect(mask);
  const BodyRegions regions = body_regions(mask, bbox);
  const auto feet = farthest_lower_pixels(mask, bbox, regions.whole.centroid, regions.split_row);
  ASSERT_TRUE(feet[0] && feet[1]);
  EXPECT_EQ(feet[0]->y, 159);
  EXPECT_EQ(feet[1]->y, 159);
  EXPECT_LE(feet[0]->x, regions.whole.centroid.x);
  EXPECT_GE(feet[1]->x, regions.whole.centroid.x);
}

TEST(SeparateFeet, FindsTheLiftedFootOnThePlantedFootsSide) {
  // A leg standing left of the centre of mass and a lifted foot just above the floor further left: both
  // eq. 3.8/3.9 tips fall on the planted foot, which is lower and so farther from the centre of mass.
  cv::Mat mask = cv::Mat::zeros(test::kImageSize, CV_8UC1);
  cv::rectangle(mask, cv::Rect(140, 40, 40, 80), cv::Scalar(255), cv::FILLED);   // trunk, height 160 in all
  cv::rectangle(mask, cv::Rect(140, 120, 12, 80), cv::Scalar(255), cv::FILLED);  // planted leg
  cv::line(mask, {146, 150}, {110, 184}, cv::Scalar(255), 8);                    // lifted leg and foot
  const cv::Rect bbox = cv::boundingRect(mask);
  const cv::Point2d com(148, 100);
  const auto tips = farthest_lower_pixels(mask, bbox, com, 120);
  ASSERT_TRUE(tips[0] && tips[1]);
  ASSERT_LT(cv::norm(*tips[0] - *tips[1]), 15.0) << *tips[0] << *tips[1];  // both on the planted foot
  const auto feet = separate_feet(mask, bbox, tips, bbox.height);
  ASSERT_TRUE(feet[0] && feet[1]);
  EXPECT_LE(cv::norm(cv::Point2d(*feet[0]) - cv::Point2d(110, 184)), 6.0) << *feet[0];  // the lifted foot
  EXPECT_EQ(feet[1]->y, 199);                                                           // the planted foot
}

TEST(SeparateFeet, KeepsTipsOnTwoFeetAndFeetTogether) {
  const cv::Mat spread = test::draw_inverted_v({125, 200}, {195, 200});
  const cv::Rect spread_box = cv::boundingRect(spread);
  const std::array<std::optional<cv::Point>, 2> apart = {cv::Point(125, 200), cv::Point(195, 200)};
  EXPECT_TRUE(separate_feet(spread, spread_box, apart, spread_box.height) == apart);
  // Feet together: one block, nothing beyond the planted foot.
  cv::Mat together = cv::Mat::zeros(test::kImageSize, CV_8UC1);
  cv::rectangle(together, cv::Rect(140, 40, 30, 161), cv::Scalar(255), cv::FILLED);
  const cv::Rect box = cv::boundingRect(together);
  const std::array<std::optional<cv::Point>, 2> tips = {cv::Point(140, 200), cv::Point(169, 200)};
  EXPECT_TRUE(separate_feet(together, box, tips, box.height) == tips);
}

// Seen from the front, walking toward the camera: the near leg (left in the image) reaches lower and its foot,
// fattened by the correlation window, spreads past the centre of mass's column; the far leg ends 18 px higher.
cv::Mat frontal_legs() {
  cv::Mat mask = cv::Mat::zeros(test::kImageSize, CV_8UC1);
  cv::rectangle(mask, cv::Rect(136, 40, 48, 80), cv::Scalar(255), cv::FILLED);   // trunk, height 160 in all
  cv::rectangle(mask, cv::Rect(140, 120, 18, 72), cv::Scalar(255), cv::FILLED);  // near leg: rows 120-191
  cv::rectangle(mask, cv::Rect(140, 192, 29, 8), cv::Scalar(255), cv::FILLED);   // near foot: columns 140-168
  cv::rectangle(mask, cv::Rect(164, 120, 16, 62), cv::Scalar(255), cv::FILLED);  // far leg: rows 120-181
  return mask;
}

TEST(TipsOnOneFoot, AreTipsWithinAFootsSpan) {
  // A 100 px tall person: one foot spans 20 px.
  EXPECT_TRUE(tips_on_one_foot({cv::Point(150, 199), cv::Point(165, 199)}, 100.0));
  EXPECT_FALSE(tips_on_one_foot({cv::Point(150, 199), cv::Point(175, 199)}, 100.0));
  EXPECT_FALSE(tips_on_one_foot({cv::Point(150, 199), std::nullopt}, 100.0));
}

TEST(FrontalLegTips, FollowEachLegDownFromTheGapBetweenThem) {
  const cv::Mat mask = frontal_legs();
  const cv::Rect bbox = cv::boundingRect(mask);
  // Eq. 3.8/3.9 and the lifted-foot search put both tips on the near foot, lower and so farther from the centre.
  const cv::Point2d com(160, 110);
  const auto report = separate_feet(mask, bbox, farthest_lower_pixels(mask, bbox, com, 120), bbox.height);
  ASSERT_TRUE(report[0] && report[1]);
  EXPECT_EQ(report[0]->y, 199) << *report[0];
  EXPECT_EQ(report[1]->y, 199) << *report[1];
  const auto tips = frontal_leg_tips(mask, bbox, 120, bbox.height);
  ASSERT_TRUE(tips);
  ASSERT_TRUE((*tips)[0] && (*tips)[1]);
  EXPECT_EQ(*(*tips)[0], cv::Point(154, 199));  // the middle of each leg's last row
  EXPECT_EQ(*(*tips)[1], cv::Point(171, 181));
}

TEST(FrontalLegTips, TouchingFeetKeepTheirSidesOfTheGap) {
  cv::Mat mask = frontal_legs();
  cv::rectangle(mask, cv::Rect(164, 182, 16, 18), cv::Scalar(255), cv::FILLED);  // the far leg down to the floor
  const cv::Rect bbox = cv::boundingRect(mask);
  const auto tips = frontal_leg_tips(mask, bbox, 120, bbox.height);
  ASSERT_TRUE(tips);
  ASSERT_TRUE((*tips)[0] && (*tips)[1]);
  EXPECT_EQ((*tips)[0]->y, 199);
  EXPECT_EQ((*tips)[1]->y, 199);
  EXPECT_LT((*tips)[0]->x, 161);
  EXPECT_GT((*tips)[1]->x, 161);
}

TEST(FrontalLegTips, NoneWhereTheLegsOverlap) {
  cv::Mat mask = cv::Mat::zeros(test::kImageSize, CV_8UC1);
  cv::rectangle(mask, cv::Rect(140, 40, 30, 161), cv::Scalar(255), cv::FILLED);
  const cv::Rect bbox = cv::boundingRect(mask);
  EXPECT_FALSE(frontal_leg_tips(mask, bbox, 120, bbox.height));
}

TEST(LocalCentroid, MovesATipTowardTheFoot) {
  const cv::Mat mask = test::draw_inverted_v();
  const cv::Point2d refined = local_centroid(mask, {125, 200}, 8.0);
  EXPECT_GT(refined.x, 125);  // up the leg, toward the apex
  EXPECT_LT(refined.y, 200);
  EXPECT_LE(cv::norm(refined - cv::Point2d(125, 200)), 8.0);
  EXPECT_TRUE(inside(mask, refined));
}

TEST(MarchToEdge, WalksOverSmallHolesButStopsAtTheEdge) {
  cv::Mat mask = cv::Mat::zeros(100, 100, CV_8UC1);
  cv::rectangle(mask, cv::Rect(45, 20, 10, 61), cv::Scalar(255), cv::FILLED);  // rows 20..80
  mask(cv::Rect(45, 40, 10, 2)).setTo(0);                                      // a 2-row hole
  const auto top = march_to_edge(mask, {50, 70}, {0, -1}, 3.0);
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->y, 20, 0.5);
  const auto stopped = march_to_edge(mask, {50, 70}, {0, -1}, 1.0);  // the hole is wider than one pixel
  ASSERT_TRUE(stopped);
  EXPECT_NEAR(stopped->y, 42, 0.5);
  EXPECT_FALSE(march_to_edge(mask, {10, 70}, {0, -1}, 3.0));  // never inside
  // Starting below the body, as a centre of mass between spread legs does.
  const auto from_below = march_to_edge(mask, {50, 95}, {0, -1}, 3.0, 20.0);
  ASSERT_TRUE(from_below);
  EXPECT_NEAR(from_below->y, 20, 0.5);
}

TEST(OnImageBorder, IsTheOutermostRing) {
  const cv::Mat mask = cv::Mat::zeros(50, 60, CV_8UC1);
  EXPECT_TRUE(on_image_border(mask, {0, 10}));
  EXPECT_TRUE(on_image_border(mask, {10, 49}));
  EXPECT_TRUE(on_image_border(mask, {59, 10}));
  EXPECT_FALSE(on_image_border(mask, {1, 48}));
}

}  // namespace
}  // namespace smc::pose
