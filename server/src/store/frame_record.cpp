#include "store/frame_record.h"

#include "core/check.h"
#include "core/frame_csv.h"

namespace smc::store {

FrameRecord make_frame_record(std::int64_t session_id, const core::FrameResult& frame) {
  FrameRecord record{session_id, frame.index, frame.time_s, {}};
  std::string rows;
  core::append_frame_csv_rows(frame, rows);
  std::size_t begin = 0;
  for (const core::PersonResult& person : frame.people) {
    const std::size_t end = rows.find('\n', begin);
    SMC_CHECK(end != std::string::npos, "append_frame_csv_rows wrote fewer rows than people");
    const core::Metrics& m = person.metrics;
    PersonRecord out;
    out.person = person.id;
    out.model_level = person.skeleton.model_level;
    out.has_com = m.has_com;
    if (m.has_com) {
      out.com_x_m = m.com_m.x;
      out.com_y_m = m.com_m.y;
      out.com_z_m = m.com_m.z;
    }
    out.speed_mps = m.speed_mps;
    out.accel_mps2 = m.accel_mps2;
    out.speed_filtered_mps = m.speed_filtered_mps;
    out.accel_filtered_mps2 = m.accel_filtered_mps2;
    out.cyclic_area_px = m.cyclic_area_px;
    out.csv_row = rows.substr(begin, end - begin);
    record.people.push_back(std::move(out));
    begin = end + 1;
  }
  return record;
}

}  // namespace smc::store
