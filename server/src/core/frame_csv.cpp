#include "core/frame_csv.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace smc::core {
namespace {

constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

void add_keypoint_columns(std::vector<std::string>& columns, std::string_view name) {
  for (const char* suffix : {"_u", "_v", "_x", "_y", "_z", "_conf"}) columns.push_back(std::string(name) + suffix);
}

void add_box_columns(std::vector<std::string>& columns, const std::string& part) {
  for (const char* suffix : {"_u_min", "_v_min", "_u_max", "_v_max"}) columns.push_back("box_" + part + suffix);
  for (const char* suffix : {"_cu", "_cv", "_length", "_width", "_deg"}) columns.push_back("obb_" + part + suffix);
}

std::vector<std::string> make_columns() {
  std::vector<std::string> columns = {"frame", "time_s", "person", "model_level", "direction"};
  for (int i = 0; i < kJointCount; ++i) add_keypoint_columns(columns, kKeypointNames[static_cast<std::size_t>(i)]);
  for (const char* name : {"com_x", "com_y", "com_z", "speed_mps", "accel_mps2", "cyclic_area_px"}) {
    columns.emplace_back(name);
  }
  for (const char* name : {"com_u", "com_v", "mask_area_px", "axis_whole_deg", "axis_upper_deg", "axis_lower_deg"}) {
    columns.emplace_back(name);
  }
  for (const char* part : {"whole", "upper", "lower"}) add_box_columns(columns, part);
  for (const char* name : {"box3d_x_min", "box3d_y_min", "box3d_z_min", "box3d_x_max", "box3d_y_max", "box3d_z_max"}) {
    columns.emplace_back(name);
  }
  for (int i = kJointCount; i < kKeypointCount; ++i) {
    add_keypoint_columns(columns, kKeypointNames[static_cast<std::size_t>(i)]);
  }
  // Tracking over time (report 2.2.1): filtered kinematics, the frame's quality, and per joint what its cells
  // hold (J_track) with the measurement before filtering.
  for (const char* name : {"speed_filtered_mps", "accel_filtered_mps2", "quality"}) columns.emplace_back(name);
  for (int i = 0; i < kJointCount; ++i) {
    const std::string name(kKeypointNames[static_cast<std::size_t>(i)]);
    for (const char* suffix : {"_track", "_mu", "_mv", "_mx", "_my", "_mz"}) columns.push_back(name + suffix);
  }
  return columns;
}

class RowWriter {
 public:
  explicit RowWriter(std::string& out) : out_(out) {}
  void text(std::string_view value) {
    separator();
    out_ += value;
  }
  void integer(long long value) {
    separator();
    out_ += std::to_string(value);
  }
  // decimals digits after the point; NaN or absent values leave the cell empty.
  void number(double value, int decimals, bool present = true) {
    separator();
    if (!present || !std::isfinite(value)) return;
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    out_ += buffer;
  }
  void empty(int cells) {
    for (int i = 0; i < cells; ++i) separator();
  }
  void end() {
    out_ += '\n';
    first_ = true;
  }

 private:
  void separator() {
    if (!first_) out_ += ',';
    first_ = false;
  }
  std::string& out_;
  bool first_ = true;
};

void write_keypoint(RowWriter& row, const KeypointEstimate& k) {
  if (!k.found) {
    row.empty(6);
    return;
  }
  const bool has_3d = k.depth != DepthSource::kNone;
  row.number(k.pixel.x, 2);
  row.number(k.pixel.y, 2);
  row.number(k.position_m.x, 4, has_3d);
  row.number(k.position_m.y, 4, has_3d);
  row.number(k.position_m.z, 4, has_3d);
  row.number(k.confidence, 3);
}

std::string_view track_name(TrackState state) {
  switch (state) {
    case TrackState::kUntracked:
      return "raw";
    case TrackState::kFiltered:
      return "filtered";
    case TrackState::kPredicted:
      return "predicted";
    case TrackState::kRejected:
      return "rejected";
  }
  return "raw";
}

void write_track(RowWriter& row, const KeypointEstimate& k) {
  if (!k.found) {
    row.empty(6);
    return;
  }
  row.text(track_name(k.track));
  // The measured pixel: a predicted joint (not measured this frame) has none.
  const bool pixel_measured = k.has_measured || k.track == TrackState::kUntracked;
  const cv::Point2d& mp = k.has_measured ? k.measured_pixel : k.pixel;
  row.number(mp.x, 2, pixel_measured);
  row.number(mp.y, 2, pixel_measured);
  const bool measured = k.has_measured || (k.track == TrackState::kUntracked && k.depth != DepthSource::kNone);
  const cv::Point3d& m = k.has_measured ? k.measured_m : k.position_m;
  row.number(m.x, 4, measured);
  row.number(m.y, 4, measured);
  row.number(m.z, 4, measured);
}

void write_axis(RowWriter& row, const PrincipalAxis& axis) {
  row.number(axis.angle_rad * kDegreesPerRadian, 2, axis.valid);
}

void write_boxes(RowWriter& row, const RegionBoxes& boxes) {
  const bool v = boxes.valid;
  row.number(boxes.axis_aligned.x, 1, v);
  row.number(boxes.axis_aligned.y, 1, v);
  row.number(boxes.axis_aligned.x + boxes.axis_aligned.width, 1, v);
  row.number(boxes.axis_aligned.y + boxes.axis_aligned.height, 1, v);
  row.number(boxes.oriented.center.x, 1, v);
  row.number(boxes.oriented.center.y, 1, v);
  row.number(boxes.oriented.size.height, 1, v);
  row.number(boxes.oriented.size.width, 1, v);
  row.number(boxes.oriented.angle, 2, v);
}

void write_person(RowWriter& row, const FrameResult& frame, const PersonResult& person) {
  const Metrics& m = person.metrics;
  row.integer(frame.index);
  row.number(frame.time_s, 4);
  row.integer(person.id);
  row.integer(person.skeleton.model_level);
  row.text(name_of(person.direction));
  for (int i = 0; i < kJointCount; ++i) write_keypoint(row, person.skeleton.points[static_cast<std::size_t>(i)]);
  row.number(m.com_m.x, 4, m.has_com);
  row.number(m.com_m.y, 4, m.has_com);
  row.number(m.com_m.z, 4, m.has_com);
  row.number(m.speed_mps, 4);
  row.number(m.accel_mps2, 4);
  row.number(m.cyclic_area_px, 0);
  row.number(m.com_px.x, 2, m.has_com);
  row.number(m.com_px.y, 2, m.has_com);
  row.number(person.mask_area_px, 0);
  write_axis(row, m.axis_whole);
  write_axis(row, m.axis_upper);
  write_axis(row, m.axis_lower);
  write_boxes(row, m.box_whole);
  write_boxes(row, m.box_upper);
  write_boxes(row, m.box_lower);
  const bool b = m.box_3d.valid;
  for (double value :
       {m.box_3d.min_m.x, m.box_3d.min_m.y, m.box_3d.min_m.z, m.box_3d.max_m.x, m.box_3d.max_m.y, m.box_3d.max_m.z}) {
    row.number(value, 4, b);
  }
  for (int i = kJointCount; i < kKeypointCount; ++i) {
    write_keypoint(row, person.skeleton.points[static_cast<std::size_t>(i)]);
  }
  row.number(m.speed_filtered_mps, 4);
  row.number(m.accel_filtered_mps2, 4);
  row.number(person.skeleton.quality, 3);
  for (int i = 0; i < kJointCount; ++i) write_track(row, person.skeleton.points[static_cast<std::size_t>(i)]);
  row.end();
}

}  // namespace

const std::vector<std::string>& frame_csv_columns() {
  static const std::vector<std::string> columns = make_columns();
  return columns;
}

std::string frame_csv_header() {
  std::string header;
  for (const std::string& column : frame_csv_columns()) {
    if (!header.empty()) header += ',';
    header += column;
  }
  return header;
}

void append_frame_csv_rows(const FrameResult& frame, std::string& out) {
  RowWriter row(out);
  for (const PersonResult& person : frame.people) write_person(row, frame, person);
}

}  // namespace smc::core
