#include "api/json_mapping.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <numbers>

#include "core/direction.h"
#include "core/keypoints.h"

namespace smc::api {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxNameLength = 200;
constexpr std::size_t kMaxNotesLength = 4000;
constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

json number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

json depth_name(core::DepthSource depth) {
  switch (depth) {
    case core::DepthSource::kDirect:
      return "direct";
    case core::DepthSource::kRoiAverage:
      return "roi_average";
    case core::DepthSource::kBodyDepth:
      return "body_depth";
    case core::DepthSource::kNone:
      break;
  }
  return "none";
}

json keypoint_json(const core::KeypointEstimate& k) {
  const bool has_depth = k.depth != core::DepthSource::kNone;
  return {{"u", k.pixel.x},
          {"v", k.pixel.y},
          {"x", has_depth ? number(k.position_m.x) : json(nullptr)},
          {"y", has_depth ? number(k.position_m.y) : json(nullptr)},
          {"z", has_depth ? number(k.position_m.z) : json(nullptr)},
          {"confidence", k.confidence},
          {"depth", depth_name(k.depth)}};
}

json axis_json(const core::PrincipalAxis& axis) {
  if (!axis.valid) return nullptr;
  return {{"u", axis.centroid.x},
          {"v", axis.centroid.y},
          {"angle_deg", axis.angle_rad * kDegreesPerRadian},
          {"elongation", number(axis.elongation)}};
}

json boxes_json(const core::RegionBoxes& boxes) {
  if (!boxes.valid) return nullptr;
  const cv::Rect2d& r = boxes.axis_aligned;
  return {{"u_min", r.x},
          {"v_min", r.y},
          {"u_max", r.x + r.width},
          {"v_max", r.y + r.height},
          {"oriented",
           {{"cu", boxes.oriented.center.x},
            {"cv", boxes.oriented.center.y},
            {"length", boxes.oriented.size.width},
            {"width", boxes.oriented.size.height},
            {"angle_deg", boxes.oriented.angle}}}};
}

json box3d_json(const core::Box3d& box) {
  if (!box.valid) return nullptr;
  return {{"min_m", {box.min_m.x, box.min_m.y, box.min_m.z}}, {"max_m", {box.max_m.x, box.max_m.y, box.max_m.z}}};
}

json bones_json(int model_level) {
  json bones = json::array();
  for (const core::Bone& bone : core::bones_of_level(model_level)) {
    bones.push_back({core::name_of(bone.from), core::name_of(bone.to)});
  }
  return bones;
}

std::string optional_string(const json& body, const char* field, std::size_t max_length) {
  const auto found = body.find(field);
  if (found == body.end() || found->is_null()) return {};
  if (!found->is_string()) throw BadRequest(std::string(field) + " must be a string, got " + found->dump());
  std::string value = found->get<std::string>();
  if (value.size() > max_length) {
    throw BadRequest(std::string(field) + " must be at most " + std::to_string(max_length) + " characters, got " +
                     std::to_string(value.size()));
  }
  return value;
}

}  // namespace

std::int64_t steady_ns(pipeline::SteadyClock::time_point time) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(time.time_since_epoch()).count();
}

double unix_ms(pipeline::SteadyClock::time_point time) {
  const auto age = pipeline::SteadyClock::now() - time;
  const auto wall =
      std::chrono::system_clock::now() - std::chrono::duration_cast<std::chrono::system_clock::duration>(age);
  return std::chrono::duration<double, std::milli>(wall.time_since_epoch()).count();
}

json person_json(const core::PersonResult& person) {
  json joints = json::object();
  for (int i = 0; i < core::kKeypointCount; ++i) {
    const auto k = static_cast<core::Keypoint>(i);
    const core::KeypointEstimate& estimate = person.skeleton[k];
    if (estimate.found) joints[std::string(core::name_of(k))] = keypoint_json(estimate);
  }
  const core::Metrics& m = person.metrics;
  json com = nullptr;
  if (m.has_com) {
    com = {{"u", m.com_px.x},
           {"v", m.com_px.y},
           {"x", number(m.com_m.x)},
           {"y", number(m.com_m.y)},
           {"z", number(m.com_m.z)}};
  }
  return {
      {"id", person.id},
      {"model_level", person.skeleton.model_level},
      {"quality", number(person.skeleton.quality)},
      {"direction", core::name_of(person.direction)},
      {"joints", joints},
      {"bones", bones_json(person.skeleton.model_level)},
      {"bbox_px", {person.bbox_px.x, person.bbox_px.y, person.bbox_px.width, person.bbox_px.height}},
      {"metrics",
       {{"com", com},
        {"speed_mps", number(m.speed_mps)},
        {"accel_mps2", number(m.accel_mps2)},
        {"speed_filtered_mps", number(m.speed_filtered_mps)},
        {"accel_filtered_mps2", number(m.accel_filtered_mps2)},
        {"cyclic_area_px", number(m.cyclic_area_px)},
        {"mask_area_px", person.mask_area_px}}},
      {"boxes",
       {{"whole", boxes_json(m.box_whole)},
        {"upper", boxes_json(m.box_upper)},
        {"lower", boxes_json(m.box_lower)},
        {"box3d", box3d_json(m.box_3d)}}},
      {"axes",
       {{"whole", axis_json(m.axis_whole)}, {"upper", axis_json(m.axis_upper)}, {"lower", axis_json(m.axis_lower)}}}};
}

json frame_message(const pipeline::LiveFrame& frame) {
  json people = json::array();
  for (const core::PersonResult& person : frame.result->people) people.push_back(person_json(person));
  return {{"type", "frame"},
          {"index", frame.result->index},
          {"time_s", frame.result->time_s},
          {"captured_ns", steady_ns(frame.captured)},
          {"captured_unix_ms", unix_ms(frame.captured)},
          {"processing_ms", frame.processing_ms},
          {"people", people}};
}

json hello_message(const ServerInfo& server, const capture::SourceInfo& source, const json& active_session) {
  json joints = json::array();
  for (int i = 0; i < core::kJointCount; ++i) joints.push_back(core::kKeypointNames[static_cast<std::size_t>(i)]);
  json keypoints = json::array();
  for (const std::string_view name : core::kKeypointNames) keypoints.push_back(name);
  json bones = json::object();
  for (int level = 1; level <= core::kMaxModelLevel; ++level) bones[std::to_string(level)] = bones_json(level);
  json channels = json::array();
  for (std::size_t c = 0; c < preview::kChannelNames.size(); ++c) {
    channels.push_back({{"id", c}, {"name", preview::kChannelNames[c]}});
  }
  return {{"type", "hello"},
          {"server", {{"name", "stereomocap"}, {"version", server.version}}},
          {"source",
           {{"description", source.description},
            {"fps", source.fps},
            {"width", source.eye_size.width},
            {"height", source.eye_size.height},
            {"frame_count", source.frame_count}}},
          {"calibration", server.calibration},
          {"joints", joints},
          {"keypoints", keypoints},
          {"bones", bones},
          {"channels", channels},
          {"session", active_session}};
}

json session_message(std::string_view event, const json& session) {
  return {{"type", "session"}, {"event", event}, {"session", session}};
}

json error_message(std::string_view code, std::string_view message) {
  return {{"type", "error"}, {"error", {{"code", code}, {"message", message}}}};
}

std::string iso8601_utc(std::int64_t unix_ms) {
  const std::time_t seconds = static_cast<std::time_t>(unix_ms / 1000);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[32];
  const std::size_t length = std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
  char millis[8];
  std::snprintf(millis, sizeof millis, ".%03dZ", static_cast<int>(unix_ms % 1000));
  return std::string(text, length) + millis;
}

json session_json(const store::SessionInfo& session) {
  const std::string base = std::string(kApiPrefix) + "/sessions/" + std::to_string(session.id);
  return {{"id", session.id},
          {"name", session.name},
          {"athlete", session.athlete},
          {"notes", session.notes},
          {"source", session.source},
          {"state", store::name_of(session.state)},
          {"started_at", iso8601_utc(session.started_at_ms)},
          {"ended_at", session.ended_at_ms ? json(iso8601_utc(*session.ended_at_ms)) : json(nullptr)},
          {"frames", session.frames},
          {"rows", session.rows},
          {"summary", session.summary},
          {"links", {{"self", base}, {"csv", base + "/frames.csv"}}}};
}

json parse_body(const std::string& body) {
  try {
    return json::parse(body);
  } catch (const json::parse_error& e) {
    throw BadRequest(std::string("request body is not valid JSON: ") + e.what());
  }
}

store::NewSession parse_new_session(const json& body) {
  if (!body.is_object()) throw BadRequest("the body must be a JSON object, got " + std::string(body.type_name()));
  for (const auto& [key, value] : body.items()) {
    if (key != "name" && key != "athlete" && key != "notes") throw BadRequest("unknown field " + key);
  }
  const auto name = body.find("name");
  if (name == body.end()) throw BadRequest("name is required");
  if (!name->is_string()) throw BadRequest("name must be a string, got " + name->dump());
  store::NewSession session;
  session.name = name->get<std::string>();
  if (session.name.empty() || session.name.size() > kMaxNameLength) {
    throw BadRequest("name must have 1 to " + std::to_string(kMaxNameLength) + " characters, got " +
                     std::to_string(session.name.size()));
  }
  session.athlete = optional_string(body, "athlete", kMaxNameLength);
  session.notes = optional_string(body, "notes", kMaxNotesLength);
  return session;
}

std::string csv_filename(const store::SessionInfo& session) {
  std::string slug;
  for (const char c : session.name) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (keep) {
      slug += c;
    } else if (!slug.empty() && slug.back() != '-') {
      slug += '-';
    }
    if (slug.size() >= 60) break;
  }
  while (!slug.empty() && slug.back() == '-') slug.pop_back();
  return "session-" + std::to_string(session.id) + (slug.empty() ? "" : "-" + slug) + ".csv";
}

}  // namespace smc::api
