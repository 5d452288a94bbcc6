// What the store keeps of one processed frame of a session: the frame's index and time (rebased to the
// session's first frame), and per person the CSV row of DESIGN section 4 plus the typed values the session
// summary needs. Built from a core::FrameResult; no OpenCV vision code. Thread-safety: values.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/result.h"

namespace smc::store {

struct PersonRecord {
  int person = 0;
  int model_level = 0;
  bool has_com = false;
  double com_x_m = core::kNaN, com_y_m = core::kNaN, com_z_m = core::kNaN;
  double speed_mps = core::kNaN;
  double accel_mps2 = core::kNaN;
  double speed_filtered_mps = core::kNaN;   // walking speed along the tracked path
  double accel_filtered_mps2 = core::kNaN;  // eq. 3.15 over the walking speeds
  double cyclic_area_px = core::kNaN;
  std::string csv_row;  // without the newline
};

struct FrameRecord {
  std::int64_t session_id = 0;
  std::int64_t frame_index = 0;  // 0 at the session's first frame
  double time_s = 0.0;           // 0 at the session's first frame
  std::vector<PersonRecord> people;
};

// frame must already carry the session-relative index and time (they are what the CSV row shows).
FrameRecord make_frame_record(std::int64_t session_id, const core::FrameResult& frame);

}  // namespace smc::store
