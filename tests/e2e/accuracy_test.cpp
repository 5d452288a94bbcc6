// Accuracy against the report's Table 4.1 (issue: "Core ... pipeline offline"): at 320x240, walking parallel
// to the camera in both directions, every joint's mean pixel error at or below the report's and each level-5
// joint detected in at least 90 % of the frames where it is visible. Seeds are fixed so the test is
// deterministic; `stereomocap evaluate --json` checks any other seed.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "e2e/run_command.h"

namespace smc::e2e {
namespace {

using nlohmann::json;

struct Bound {
  const char* joint;  // name in evaluate --json
  double report_mean_px;
};

// Table 4.1 of the report; hip_1/hip_2 and foot_1/foot_2 ignore left/right as its starred rows do.
constexpr Bound kTable41[] = {{"head", 5.81},    {"neck", 5.40},       {"waist", 5.52},
                              {"hip_1", 7.47},   {"hip_2", 7.22},      {"foot_1", 13.94},
                              {"foot_2", 14.40}, {"foot_left", 32.74}, {"foot_right", 33.90}};
constexpr const char* kLevel5Joints[] = {"head", "neck", "waist", "hip_left", "hip_right", "foot_left", "foot_right"};

struct Case {
  const char* scenario;
  int seed;
};

class Table41 : public ::testing::TestWithParam<Case> {};

TEST_P(Table41, MeanPixelErrorsAtOrBelowTheReportAndLevel5Detected) {
  const Case c = GetParam();
  const TempFolder folder("accuracy");
  const std::string recording = (folder.path() / "rec").string();
  const CommandResult synth =
      run_stereomocap({"synth", "--scenario", c.scenario, "--seed", std::to_string(c.seed), "--out", recording});
  ASSERT_EQ(synth.exit_code, 0) << synth.err;
  const CommandResult evaluate = run_stereomocap({"evaluate", recording, "--json"});
  ASSERT_EQ(evaluate.exit_code, 0) << evaluate.err;
  const json report = json::parse(evaluate.out);
  const CommandResult table = run_stereomocap({"evaluate", recording});
  SCOPED_TRACE(table.out);
  for (const Bound& bound : kTable41) {
    const json& joint = report["joints"][bound.joint];
    ASSERT_TRUE(joint["mean_px"].is_number()) << bound.joint;
    EXPECT_LE(joint["mean_px"].get<double>(), bound.report_mean_px) << bound.joint;
  }
  // A joint hidden in every frame (the far hip of a side view) has no detection rate (null).
  int rated = 0;
  for (const char* name : kLevel5Joints) {
    const json& detected = report["joints"][name]["detected"];
    if (detected.is_null()) continue;
    ++rated;
    EXPECT_GE(detected.get<double>(), 0.90) << name;
  }
  EXPECT_GE(rated, 6);
}

INSTANTIATE_TEST_SUITE_P(WalkingParallelToTheCamera, Table41,
                         ::testing::Values(Case{"walk-left-right", 2}, Case{"walk-left-right", 9},
                                           Case{"walk-right-left", 4}, Case{"walk-right-left", 13}),
                         [](const ::testing::TestParamInfo<Case>& case_info) {
                           std::string name =
                               std::string(case_info.param.scenario) + "_seed" + std::to_string(case_info.param.seed);
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace smc::e2e
