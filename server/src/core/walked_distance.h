// Distance walked by a person's centre of mass, for the run and session summaries. While the walking speed
// (the filtered speed along the tracked path, metrics/path_speed.h) is known, the distance grows by it times
// the time since the last frame, and not at all below kStandingSpeedMps: a person standing still sways, waves
// and the depth noise moves the raw centre of mass by centimetres per frame (stand-wave's raw chords summed to
// 1.1 m in 6 s). The walking speed appears about a second into a track; when it does, that stretch counts as
// walked at it. A track that never has one (shorter than that, or rows stored before schema version 3) counts
// the chords of its raw centre of mass sampled every step_frames (the speed window), so frame-to-frame jitter
// does not add length. Thread-safety: not thread-safe (a local accumulator).
#pragma once

#include <cmath>
#include <cstdint>

namespace smc::core {

// Below this walking speed the person is standing: sway and noise, not distance (the walking speed's error is
// about 0.03 m/s, the slowest walking about 0.5 m/s).
inline constexpr double kStandingSpeedMps = 0.15;

class WalkedDistance {
 public:
  explicit WalkedDistance(int step_frames) : step_frames_(step_frames) {}

  struct Sample {
    std::int64_t frame_index = 0;
    double time_s = 0.0;
    double x = 0, y = 0, z = 0;               // centre of mass in the camera frame, m
    double walking_speed_mps = std::nan("");  // NaN when unknown
  };

  // A frame with the person's centre of mass, in increasing frame_index order.
  void add(const Sample& s) {
    if (!has_last_) track_start_s_ = s.time_s;
    if (std::isfinite(s.walking_speed_mps)) {
      // The first walking speed of a track stands for the stretch before it, whose chords it replaces; later
      // ones (after a frame without one) keep the chords walked in between.
      const double since_s = s.time_s - (walking_known_ ? last_time_s_ : track_start_s_);
      if (walking_known_) distance_m_ += chords_m_;
      if (s.walking_speed_mps >= kStandingSpeedMps) distance_m_ += s.walking_speed_mps * since_s;
      walking_known_ = true;
      chords_m_ = 0.0;
      chord_start_ = s;  // the chords start again from here when the walking speed is lost
    } else if (!has_last_) {
      chord_start_ = s;
    } else if (s.frame_index - chord_start_.frame_index >= step_frames_) {
      chords_m_ += std::hypot(s.x - chord_start_.x, s.y - chord_start_.y, s.z - chord_start_.z);
      chord_start_ = s;
    }
    last_time_s_ = s.time_s;
    has_last_ = true;
  }
  // A frame without the person (or without a centre of mass): the track is broken.
  void gap() {
    distance_m_ += chords_m_;
    chords_m_ = 0.0;
    walking_known_ = false;
    has_last_ = false;
  }
  // The distance so far, the current track's chords included.
  double metres() const { return distance_m_ + chords_m_; }

 private:
  int step_frames_;
  double distance_m_ = 0.0;
  double chords_m_ = 0.0;  // the current track's raw chords since the walking speed was last known
  double track_start_s_ = 0.0, last_time_s_ = 0.0;
  bool walking_known_ = false;
  // Plain members with a flag rather than std::optional: GCC 12 misreads optional's storage here as
  // uninitialised (-Wmaybe-uninitialized).
  bool has_last_ = false;
  Sample chord_start_;
};

}  // namespace smc::core
