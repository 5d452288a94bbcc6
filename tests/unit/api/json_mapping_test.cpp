// JSON mapping of core types to the WebSocket and REST messages, and validation of client bodies.
#include <gtest/gtest.h>

#include "api/json_mapping.h"

namespace smc::api {
namespace {

using nlohmann::json;

core::FrameResult frame_with_person() {
  core::FrameResult frame;
  frame.index = 12;
  frame.time_s = 0.4;
  core::PersonResult person;
  person.id = 0;
  person.direction = core::Direction::kLeftToRight;
  person.skeleton.model_level = 2;
  core::KeypointEstimate& waist = person.skeleton[core::Keypoint::kWaist];
  waist.found = true;
  waist.pixel = {160, 120};
  waist.position_m = {0.1, 0.2, 3.5};
  waist.depth = core::DepthSource::kRoiAverage;
  waist.confidence = 0.8;
  core::KeypointEstimate& head = person.skeleton[core::Keypoint::kHead];
  head.found = true;
  head.pixel = {160, 40};  // no depth
  person.metrics.speed_mps = core::kNaN;
  person.metrics.accel_mps2 = 0.5;
  person.metrics.speed_filtered_mps = 1.25;
  person.metrics.cyclic_area_px = 812;
  person.metrics.axis_whole = {true, {160, 120}, 1.5707963267948966, 3.0};
  frame.people.push_back(person);
  return frame;
}

TEST(FrameMessage, CarriesPeopleJointsBonesAndMetrics) {
  const pipeline::LiveFrame live{std::make_shared<const core::FrameResult>(frame_with_person()),
                                 pipeline::SteadyClock::time_point(std::chrono::nanoseconds(123456789)), 4.5};
  const json message = frame_message(live);
  EXPECT_EQ(message["type"], "frame");
  EXPECT_EQ(message["index"], 12);
  EXPECT_EQ(message["captured_ns"], 123456789);
  EXPECT_EQ(message["processing_ms"], 4.5);
  const json& person = message["people"][0];
  EXPECT_EQ(person["direction"], "left_to_right");
  EXPECT_EQ(person["model_level"], 2);
  EXPECT_EQ(person["joints"]["waist"]["z"], 3.5);
  EXPECT_EQ(person["joints"]["waist"]["depth"], "roi_average");
  EXPECT_TRUE(person["joints"]["head"]["z"].is_null());  // pixel only
  EXPECT_FALSE(person["joints"].contains("neck"));       // not found: absent
  EXPECT_EQ(person["bones"].size(), core::bones_of_level(2).size());
  EXPECT_TRUE(person["metrics"]["speed_mps"].is_null());  // NaN is null
  EXPECT_EQ(person["metrics"]["accel_mps2"], 0.5);
  EXPECT_EQ(person["metrics"]["speed_filtered_mps"], 1.25);
  EXPECT_TRUE(person["metrics"]["accel_filtered_mps2"].is_null());
  EXPECT_NEAR(person["axes"]["whole"]["angle_deg"].get<double>(), 90.0, 1e-9);
  EXPECT_TRUE(person["boxes"]["whole"].is_null());
  EXPECT_NO_THROW(static_cast<void>(message.dump()));
}

TEST(HelloMessage, ListsJointsBonesAndChannels) {
  const capture::SourceInfo source{"recording:/x", 30.0, {320, 240}, 91};
  const json hello = hello_message({"0.1.0", {{"baseline_m", 0.12}}}, source, nullptr);
  EXPECT_EQ(hello["type"], "hello");
  EXPECT_EQ(hello["joints"].size(), 13u);
  EXPECT_EQ(hello["keypoints"].size(), 16u);
  for (int level = 1; level <= 5; ++level) {
    EXPECT_EQ(hello["bones"][std::to_string(level)].size(), core::bones_of_level(level).size());
  }
  EXPECT_EQ(hello["channels"][1]["name"], "overlay");
  EXPECT_EQ(hello["source"]["width"], 320);
  EXPECT_TRUE(hello["session"].is_null());
}

TEST(ParseNewSession, AcceptsNameAthleteNotes) {
  const store::NewSession session = parse_new_session(json{{"name", "run"}, {"athlete", "Ann"}, {"notes", "wet"}});
  EXPECT_EQ(session.name, "run");
  EXPECT_EQ(session.athlete, "Ann");
  EXPECT_EQ(session.notes, "wet");
}

void expect_refused(const json& body, const std::string& message_start) {
  try {
    parse_new_session(body);
    ADD_FAILURE() << "accepted " << body.dump();
  } catch (const BadRequest& e) {
    EXPECT_EQ(std::string(e.what()).substr(0, message_start.size()), message_start) << e.what();
  }
}

TEST(ParseNewSession, RefusesNamingTheField) {
  expect_refused(json::array(), "the body must be a JSON object");
  expect_refused(json::object(), "name is required");
  expect_refused(json{{"name", 5}}, "name must be a string, got 5");
  expect_refused(json{{"name", ""}}, "name must have 1 to 200 characters");
  expect_refused(json{{"name", std::string(201, 'x')}}, "name must have 1 to 200 characters");
  expect_refused(json{{"name", "x"}, {"athlete", true}}, "athlete must be a string, got true");
  expect_refused(json{{"name", "x"}, {"notes", 1.5}}, "notes must be a string");
  expect_refused(json{{"name", "x"}, {"colour", "red"}}, "unknown field colour");
}

TEST(ParseBody, NamesBadJson) {
  EXPECT_THROW(parse_body("{\"name\":"), BadRequest);
  EXPECT_EQ(parse_body("{\"a\":1}")["a"], 1);
}

TEST(SessionJson, DatesAndLinks) {
  store::SessionInfo session;
  session.id = 3;
  session.name = "Morning run!";
  session.state = store::SessionState::kInterrupted;
  session.started_at_ms = 1'700'000'000'123;
  const json body = session_json(session);
  EXPECT_EQ(body["started_at"], "2023-11-14T22:13:20.123Z");
  EXPECT_TRUE(body["ended_at"].is_null());
  EXPECT_EQ(body["state"], "interrupted");
  EXPECT_EQ(body["links"]["csv"], "/api/v1/sessions/3/frames.csv");
  EXPECT_EQ(csv_filename(session), "session-3-Morning-run.csv");
  session.name = "../../etc";
  EXPECT_EQ(csv_filename(session), "session-3-etc.csv");
}

}  // namespace
}  // namespace smc::api
