#include "synth/synth.h"

#include <cmath>
#include <sstream>

#include "capture/recording_format.h"
#include "capture/recording_writer.h"
#include "core/check.h"
#include "core/validation.h"
#include "synth/body_model.h"
#include "synth/gait.h"
#include "synth/renderer.h"
#include "synth/scenarios.h"
#include "synth/sensor.h"
#include "synth/stereo_rig.h"
#include "synth/truth.h"

namespace smc::synth {
namespace {

constexpr int kMinWidth = 64, kMinHeight = 48, kMaxWidth = 1920, kMaxHeight = 1080;
constexpr int kMaxFrames = 1000000;

std::string size_text(const cv::Size& size) { return std::to_string(size.width) + "x" + std::to_string(size.height); }

void throw_if_invalid(const SynthOptions& options) {
  const std::vector<std::string> errors = options.validate();
  if (errors.empty()) return;
  std::string message;
  for (const std::string& error : errors) message += (message.empty() ? "" : "; ") + error;
  throw core::InputError(message);
}

}  // namespace

std::vector<ScenarioInfo> list_scenarios() {
  std::vector<ScenarioInfo> list;
  for (const ScenarioEntry& e : scenario_catalogue()) list.push_back({e.name, e.description});
  return list;
}

std::vector<std::string> SynthOptions::validate() const {
  core::Validator v("synth");
  if (!is_known_scenario(scenario)) v.fail("scenario", "one of " + known_scenario_names(), "\"" + scenario + "\"");
  v.in_range("frames", frames, 0, kMaxFrames);
  if (size.width < kMinWidth || size.height < kMinHeight || size.width > kMaxWidth || size.height > kMaxHeight) {
    v.fail("size", "in [" + size_text({kMinWidth, kMinHeight}) + ", " + size_text({kMaxWidth, kMaxHeight}) + "]",
           size_text(size));
  }
  v.in_range("distance_m", distance_m, 2.0, 5.0);
  v.in_range("speed_mps", speed_mps, 0.3, 2.5);
  v.in_range("fps", fps, 1.0, 120.0);
  return v.take();
}

struct SyntheticSource::Impl {
  explicit Impl(const SynthOptions& o, bool loop_forever)
      : options(o),
        loop(loop_forever),
        shape(body_shape_from_seed(o.seed)),
        gait(shape, o.speed_mps),
        scenario(o.scenario, o.distance_m, o.speed_mps, gait.stride_m()),
        rig(make_stereo_rig(o.size)),
        geometry(stereo::compute_rectified_geometry(rig.calibration)),
        renderer(rig, scenario.room(rig.floor_y_m), room_appearance_from_seed(o.seed),
                 body_appearance_from_seed(o.seed), scenario.lighting()) {
    natural_frames = std::max<std::int64_t>(1, std::llround(scenario.duration_s() * o.fps));
    frame_count = o.frames > 0 ? o.frames : natural_frames;
  }

  core::StereoFrame render(std::int64_t index) {
    SMC_CHECK(index >= 0, index);
    const double time_s = static_cast<double>(index) / options.fps;
    // Past the natural length the scenario starts over.
    const double scenario_time_s = static_cast<double>(index % natural_frames) / options.fps;
    const PersonState state = scenario.person_at(scenario_time_s, gait);
    const PosedBody body =
        pose_body(shape, scenario.angles_at(state, gait), {state.position_xz, state.forward, rig.floor_y_m});
    const SceneState scene = scenario.scene_at(scenario_time_s);
    core::StereoFrame frame;
    frame.index = index;
    frame.time_s = time_s;
    renderer.render(0, body, scene, radiance, labels);
    expose(radiance, left_sensor(), options.seed, index, 0, frame.left);
    left_labels = labels.clone();
    renderer.render(1, body, scene, radiance, labels);
    expose(radiance, right_sensor(), options.seed, index, 1, frame.right);
    truth = make_ground_truth(body, scene, renderer, geometry, index, time_s);
    return frame;
  }

  SynthOptions options;
  bool loop;
  BodyShape shape;
  GaitModel gait;
  Scenario scenario;
  StereoRig rig;
  stereo::RectifiedGeometry geometry;
  Renderer renderer;
  std::int64_t natural_frames = 1;
  std::int64_t frame_count = 1;
  std::int64_t next_index = 0;
  capture::GroundTruthRow truth;
  cv::Mat left_labels;
  cv::Mat radiance, labels;  // scratch, reused between frames
};

SyntheticSource::SyntheticSource(const SynthOptions& options, bool loop) {
  throw_if_invalid(options);
  impl_ = std::make_unique<Impl>(options, loop);
}

SyntheticSource::~SyntheticSource() = default;

capture::SourceInfo SyntheticSource::info() const {
  return {"synthetic:" + impl_->options.scenario, impl_->options.fps, impl_->options.size,
          impl_->loop ? 0 : impl_->frame_count};
}

std::optional<core::StereoFrame> SyntheticSource::next() {
  if (!impl_->loop && impl_->next_index >= impl_->frame_count) return std::nullopt;
  return impl_->render(impl_->next_index++);
}

core::StereoFrame SyntheticSource::render(std::int64_t index) { return impl_->render(index); }

const stereo::StereoCalibration& SyntheticSource::calibration() const { return impl_->rig.calibration; }
const stereo::RectifiedGeometry& SyntheticSource::rectified_geometry() const { return impl_->geometry; }
const capture::GroundTruthRow& SyntheticSource::ground_truth() const { return impl_->truth; }
const cv::Mat& SyntheticSource::left_labels() const { return impl_->left_labels; }
std::int64_t SyntheticSource::natural_frames() const { return impl_->natural_frames; }
std::int64_t SyntheticSource::frame_count() const { return impl_->frame_count; }
double SyntheticSource::body_height_m() const { return impl_->shape.height_m; }
const SynthOptions& SyntheticSource::options() const { return impl_->options; }

std::string SyntheticSource::source_text() const {
  return "synth " + impl_->options.scenario + " seed " + std::to_string(impl_->options.seed);
}

SynthSummary generate_recording(const SynthOptions& options, const std::filesystem::path& out_dir) {
  SyntheticSource source(options);
  capture::RecordingWriter writer(out_dir, {options.fps, options.size, source.source_text()});
  const capture::RecordingPaths paths{out_dir};
  capture::GroundTruthWriter truth(paths.groundtruth());
  int frames = 0;
  while (const std::optional<core::StereoFrame> frame = source.next()) {
    writer.write(*frame);
    truth.write(source.ground_truth());
    ++frames;
  }
  writer.finish();
  truth.finish();
  stereo::save_calibration(source.calibration(), paths.calibration());
  return {frames, frames / options.fps, options.scenario};
}

}  // namespace smc::synth
