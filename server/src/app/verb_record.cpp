// `stereomocap record --source SPEC --out DIR [--seconds S] [--size WxH] [--fps F] [--format F] [--calibration
// FILE]`: records raw stereo frames into a recording folder (DESIGN section 3) that `process` and `serve` read.
// Capture runs on this thread, the writing on the recorder's own thread (capture/raw_recorder.h): JPEG frames
// (a recording, a UVC camera in MJPEG) are stored untouched, so processing the copy gives the original's
// results. Stops after --seconds of source time, at the end of a bounded source, or on SIGINT/SIGTERM.
#include <pthread.h>

#include <atomic>
#include <csignal>
#include <iostream>
#include <mutex>
#include <thread>

#include "app/live_source.h"
#include "app/verbs.h"
#include "capture/raw_recorder.h"
#include "core/check.h"

namespace smc::app {
namespace {

struct RecordArgs {
  std::string source;
  std::filesystem::path out;
  std::optional<double> seconds;
  CameraFlags camera;
};

// Blocks SIGINT and SIGTERM in every thread and waits for them on one: no handler state is global.
class SignalWatcher {
 public:
  explicit SignalWatcher(std::function<void()> on_signal) {
    sigemptyset(&signals_);
    sigaddset(&signals_, SIGINT);
    sigaddset(&signals_, SIGTERM);
    sigaddset(&signals_, SIGUSR1);  // our own wake-up at the end
    pthread_sigmask(SIG_BLOCK, &signals_, nullptr);
    thread_ = std::thread([this, on_signal = std::move(on_signal)] {
      int signal = 0;
      sigwait(&signals_, &signal);
      if (signal != SIGUSR1) on_signal();
    });
  }
  ~SignalWatcher() {
    pthread_kill(thread_.native_handle(), SIGUSR1);
    thread_.join();
  }
  SignalWatcher(const SignalWatcher&) = delete;
  SignalWatcher& operator=(const SignalWatcher&) = delete;

 private:
  sigset_t signals_{};
  std::thread thread_;
};

int run_record(const RecordArgs& args) {
  if (args.seconds && !(*args.seconds > 0)) throw core::InputError("--seconds must be > 0");
  if (std::filesystem::exists(args.out / "recording.json")) {
    throw core::InputError("--out " + args.out.string() + ": already holds a recording; choose another folder");
  }
  // Before any thread starts, so that every thread inherits the blocked signals.
  std::atomic<bool> stopping = false;
  std::mutex source_mutex;  // guards interruptible against the source's destruction
  capture::StereoSource* interruptible = nullptr;
  const SignalWatcher watcher([&] {
    stopping = true;
    const std::lock_guard lock(source_mutex);
    if (interruptible != nullptr) interruptible->interrupt();
  });
  // Colour for cameras delivering YUYV (a recording keeps colour); JPEG packets pass through either way.
  CaptureSource opened = open_capture_source(args.source, args.camera, {false, false, capture::ColorMode::kColor});
  if (!opened.live && !args.seconds && opened.source->info().frame_count == 0) {
    throw core::InputError("--seconds is required with an unbounded source");
  }
  const capture::SourceInfo info = opened.source->info();
  capture::RawRecorderOptions options;
  options.fps = info.fps;
  options.eye_size = info.eye_size;
  options.source = info.description;
  if (opened.calibration_file) options.calibration = *opened.calibration_file;
  capture::RawRecorder recorder(args.out, options);
  if (!opened.calibration_file && opened.calibration) {
    stereo::save_calibration(*opened.calibration, args.out / "calibration.yml");
  }
  std::cerr << "recording " << info.description << " (" << info.eye_size.width << "x" << info.eye_size.height << " at "
            << info.fps << " frames/s) into " << args.out.string() << "; Ctrl-C stops\n";

  capture::StereoSource& source = *opened.source;
  {
    const std::lock_guard lock(source_mutex);
    interruptible = &source;
  }
  if (stopping) source.interrupt();
  std::optional<double> first_time_s;
  std::int64_t frames = 0;
  while (std::optional<core::StereoFrame> frame = source.next()) {
    if (!first_time_s) first_time_s = frame->time_s;
    if (stopping || (args.seconds && frame->time_s - *first_time_s >= *args.seconds)) break;
    recorder.add(*frame);
    ++frames;
  }
  {
    const std::lock_guard lock(source_mutex);
    interruptible = nullptr;
  }
  const capture::RawRecorderCounters counters = recorder.finish();
  std::cout << "recorded " << counters.frames_written << " of " << frames << " frames into " << args.out.string()
            << " (" << counters.frames_dropped << " dropped)\n";
  return 0;
}

}  // namespace

Verb add_record_verb(CLI::App& app) {
  auto args = std::make_shared<RecordArgs>();
  CLI::App* command = app.add_subcommand("record", "Record raw stereo frames from a source into a recording folder");
  command
      ->add_option("--source", args->source,
                   "uvc[:VID:PID[:SERIAL]], uvc-pair:A,B, v4l2:/dev/videoN, recording:PATH or synthetic:SCENARIO")
      ->required();
  command->add_option("--out", args->out, "Recording folder to create")->required();
  command->add_option("--seconds", args->seconds, "Stop after this many seconds of source time");
  add_camera_flags(*command, args->camera, true);
  return {command, [args] { return run_record(*args); }};
}

}  // namespace smc::app
