// The REST handlers on a live pipeline fed by a hand-made source and processor: status, config patches with
// validation, the session lifecycle with conflicts, and the streamed CSV; the bridge publishes one frame message
// per processed frame to the hub.
#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "api/service.h"
#include "core/frame_csv.h"

namespace smc::api {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;
namespace http = net::http;

class TickSource final : public capture::StereoSource {
 public:
  capture::SourceInfo info() const override { return {"test:ticks", 100.0, {16, 12}, 0}; }
  std::optional<core::StereoFrame> next() override {
    core::StereoFrame frame{index_, static_cast<double>(index_) / 100.0, cv::Mat(12, 16, CV_8U, cv::Scalar(0)), {}, {}};
    frame.right = frame.left;
    ++index_;
    return frame;
  }

 private:
  std::int64_t index_ = 0;
};

class OnePersonProcessor final : public pipeline::FrameProcessor {
 public:
  std::vector<core::FrameResult> process(const core::StereoFrame& frame) override {
    core::FrameResult result{frame.index, frame.time_s, {}, {}};
    core::PersonResult person;
    person.skeleton.model_level = 1;
    result.people.push_back(person);
    return {result};
  }
  preview::PreviewSources preview_sources(pipeline::ChannelSet) const override { return {}; }
};

class CountingClient final : public net::Client {
 public:
  void deliver_frame(const net::Message& message, net::SteadyClock::time_point) override {
    const std::lock_guard lock(mutex);
    last = message;
    ++frames;
  }
  void deliver_event(const net::Message& message) override {
    const std::lock_guard lock(mutex);
    events.push_back(json::parse(*message));
  }
  void deliver_preview(preview::Channel, const net::Message&, const net::Message&) override {}
  void close() override {}
  std::mutex mutex;
  int frames = 0;
  net::Message last;
  std::vector<json> events;
};

class ServiceTest : public ::testing::Test {
 protected:
  ServiceTest()
      : data_(std::filesystem::temp_directory_path() / ("smc_api_" + std::to_string(std::random_device()()))),
        store_(data_),
        recorder_(store_, {50ms, 100}),
        live_(
            std::make_unique<TickSource>(),
            [](const pipeline::Config&) { return std::make_unique<OnePersonProcessor>(); }, pipeline::Config{}),
        hub_(10),
        service_(live_, store_, recorder_, hub_, {"test", json::object()}, "/nonexistent/openapi.yaml") {
    service_.register_routes(router_);
    service_.connect();
    hub_.add(client_, {}, true);
    live_.start();
  }
  ~ServiceTest() override {
    live_.stop();
    service_.disconnect();
    std::filesystem::remove_all(data_);
  }

  net::Reply call(http::verb method, const std::string& path, const std::string& body = "") {
    net::Request request{method, path, 11};
    request.body() = body;
    const std::optional<net::Reply> reply = router_.route(request, {path, {}});
    EXPECT_TRUE(reply) << path;
    return *reply;
  }
  std::pair<http::status, json> call_json(http::verb method, const std::string& path, const std::string& body = "") {
    const net::Response response = std::get<net::Response>(call(method, path, body));
    return {response.result(), response.body().empty() ? json() : json::parse(response.body())};
  }

  std::filesystem::path data_;
  store::SessionStore store_;
  store::SessionRecorder recorder_;
  pipeline::LivePipeline live_;
  net::Hub hub_;
  net::Router router_;
  Service service_;
  std::shared_ptr<CountingClient> client_ = std::make_shared<CountingClient>();
};

TEST_F(ServiceTest, PublishesOneFrameMessagePerFrame) {
  std::this_thread::sleep_for(300ms);
  const std::lock_guard lock(client_->mutex);
  EXPECT_GT(client_->frames, 15);
  const json last = json::parse(*client_->last);
  EXPECT_EQ(last["type"], "frame");
  EXPECT_EQ(last["people"].size(), 1u);
}

TEST_F(ServiceTest, StatusReportsTheSource) {
  std::this_thread::sleep_for(200ms);
  const auto [status, body] = call_json(http::verb::get, "/api/v1/status");
  EXPECT_EQ(status, http::status::ok);
  EXPECT_EQ(body["source"]["description"], "test:ticks");
  EXPECT_EQ(body["source"]["state"], "running");
  EXPECT_GT(body["frames"]["processed"].get<int>(), 5);
  EXPECT_TRUE(body["active_session"].is_null());
}

TEST_F(ServiceTest, ConfigPatchIsValidatedAndApplied) {
  auto [status, body] = call_json(http::verb::patch, "/api/v1/config", R"({"pose": {"model_level": 4}})");
  EXPECT_EQ(status, http::status::ok);
  EXPECT_EQ(body["pose"]["model_level"], 4);
  EXPECT_EQ(live_.config().pose.model_level, 4);
  std::tie(status, body) = call_json(http::verb::patch, "/api/v1/config", R"({"stereo": {"num_disparities": 50}})");
  EXPECT_EQ(status, http::status::bad_request);
  EXPECT_EQ(body["error"]["message"], "stereo.num_disparities must be a positive multiple of 16, got 50");
  std::tie(status, body) = call_json(http::verb::patch, "/api/v1/config", "[");
  EXPECT_EQ(status, http::status::bad_request);
  EXPECT_EQ(live_.config().pose.model_level, 4);  // refused patches change nothing
}

TEST_F(ServiceTest, SessionLifecycle) {
  auto [status, body] = call_json(http::verb::post, "/api/v1/sessions", R"({"name": "unit"})");
  ASSERT_EQ(status, http::status::created);
  const std::string id = std::to_string(body["id"].get<int>());
  EXPECT_EQ(body["source"], "test:ticks");
  std::tie(status, body) = call_json(http::verb::post, "/api/v1/sessions", R"({"name": "two"})");
  EXPECT_EQ(status, http::status::conflict);
  std::this_thread::sleep_for(300ms);
  std::tie(status, body) = call_json(http::verb::delete_, "/api/v1/sessions/" + id);
  EXPECT_EQ(status, http::status::conflict);
  std::tie(status, body) = call_json(http::verb::post, "/api/v1/sessions/" + id + "/stop");
  ASSERT_EQ(status, http::status::ok);
  EXPECT_EQ(body["state"], "finished");
  const std::int64_t rows = body["rows"].get<std::int64_t>();
  EXPECT_GT(rows, 10);
  EXPECT_EQ(body["summary"]["frames"], body["frames"]);

  net::StreamedReply csv =
      std::get<net::StreamedReply>(call(http::verb::get, "/api/v1/sessions/" + id + "/frames.csv"));
  EXPECT_EQ(csv.header[http::field::content_disposition], "attachment; filename=\"session-" + id + "-unit.csv\"");
  std::string text, chunk;
  bool more = true;
  while (more) {
    chunk.clear();
    more = csv.next(chunk);
    text += chunk;
  }
  EXPECT_EQ(text.substr(0, text.find('\n')), core::frame_csv_header());
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), rows + 1);

  std::tie(status, body) = call_json(http::verb::delete_, "/api/v1/sessions/" + id);
  EXPECT_EQ(status, http::status::no_content);
  std::tie(status, body) = call_json(http::verb::get, "/api/v1/sessions/" + id);
  EXPECT_EQ(status, http::status::not_found);
  const std::lock_guard lock(client_->mutex);
  ASSERT_EQ(client_->events.size(), 3u);
  EXPECT_EQ(client_->events[0]["event"], "started");
  EXPECT_EQ(client_->events[1]["event"], "stopped");
  EXPECT_EQ(client_->events[2]["event"], "deleted");
}

TEST_F(ServiceTest, BadSessionIdsAreNotFound) {
  for (const char* id : {"0", "-1", "abc", "99999999999999999999", "7"}) {
    const auto [status, body] = call_json(http::verb::get, std::string("/api/v1/sessions/") + id);
    EXPECT_EQ(status, http::status::not_found) << id;
    EXPECT_EQ(body["error"]["code"], "not_found");
  }
}

}  // namespace
}  // namespace smc::api
