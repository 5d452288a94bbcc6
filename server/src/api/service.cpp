#include "api/service.h"

#include <spdlog/spdlog.h>

#include <fstream>
#include <sstream>

#include "core/check.h"
#include "core/frame_csv.h"

namespace smc::api {
namespace {

using nlohmann::json;
namespace http = net::http;

constexpr std::size_t kCsvChunkBytes = 64 * 1024;
// How long POST /sessions with record_raw waits for the processing thread to start the session at a frame.
constexpr auto kRawStartTimeout = std::chrono::seconds(5);

net::Reply ok_json(const net::Request& request, const json& body, http::status status = http::status::ok) {
  return net::json_response(status, body.dump(), request.version());
}

net::Reply error(const net::Request& request, http::status status, std::string_view message) {
  return net::json_error(status, net::error_code_of(status), message, request.version());
}

// Session ids are positive integers; anything else names no session.
std::optional<std::int64_t> session_id(const net::PathParams& params) {
  const auto found = params.find("id");
  if (found == params.end() || found->second.empty() || found->second.size() > 18) return std::nullopt;
  std::int64_t id = 0;
  for (const char c : found->second) {
    if (c < '0' || c > '9') return std::nullopt;
    id = id * 10 + (c - '0');
  }
  return id > 0 ? std::optional(id) : std::nullopt;
}

std::string no_session(const net::PathParams& params) {
  const auto found = params.find("id");
  return "no session " + (found == params.end() ? std::string() : json(found->second).dump());
}

json latency_json(double p50, double p90, double p99, double max, std::size_t samples) {
  return {{"p50_ms", p50}, {"p90_ms", p90}, {"p99_ms", p99}, {"max_ms", max}, {"samples", samples}};
}

}  // namespace

Service::Service(pipeline::LivePipeline& live, store::SessionStore& store, store::SessionRecorder& recorder,
                 net::Hub& hub, ServerInfo info, std::filesystem::path openapi_file)
    : live_(live),
      store_(store),
      recorder_(recorder),
      hub_(hub),
      info_(std::move(info)),
      openapi_file_(std::move(openapi_file)) {}

Service::~Service() { disconnect(); }

void Service::connect() {
  subscriptions_.push_back(live_.subscribe_frames([this](const pipeline::LiveFrame& frame) {
    // Serialized once here, shared by every WebSocket session.
    hub_.publish_frame(std::make_shared<const std::string>(frame_message(frame).dump()), frame.captured);
    on_frame(frame);
  }));
  subscriptions_.push_back(live_.tap_frames([this](const core::StereoFrame& frame) { return frame_tap(frame); }));
  if (health_) {
    health_->set_listener([this](const capture::HealthSnapshot& snapshot) {
      const json message = {{"type", "source"},
                            {"state", capture::name_of(snapshot.state)},
                            {"error", snapshot.error.empty() ? json(nullptr) : json(snapshot.error)},
                            {"reconnects", snapshot.reconnects}};
      hub_.publish_event(std::make_shared<const std::string>(message.dump()));
    });
  }
  subscriptions_.push_back(live_.subscribe_previews([this](const pipeline::PreviewFrame& preview) {
    hub_.publish_preview(preview.channel, preview.jpeg, preview.captured);
  }));
  hub_.set_watch_factory([this](preview::Channel channel, double max_fps) -> std::shared_ptr<void> {
    return std::make_shared<pipeline::Subscription>(live_.watch(channel, max_fps));
  });
  hub_.set_hello_provider([this] {
    return std::make_shared<const std::string>(hello_message(info_, live_.source_info(), active_session_json()).dump());
  });
}

void Service::disconnect() {
  if (health_) health_->set_listener(nullptr);
  subscriptions_.clear();
  hub_.set_watch_factory(nullptr);
}

void Service::register_routes(net::Router& router) {
  const std::string v1 = kApiPrefix;
  router.add(http::verb::get, v1 + "/health", [this](const auto& r, const auto&, const auto&) { return health(r); });
  router.add(http::verb::get, v1 + "/status", [this](const auto& r, const auto&, const auto&) { return status(r); });
  router.add(http::verb::get, v1 + "/config",
             [this](const auto& r, const auto&, const auto&) { return get_config(r); });
  router.add(http::verb::patch, v1 + "/config",
             [this](const auto& r, const auto&, const auto&) { return patch_config(r); });
  router.add(http::verb::get, v1 + "/sessions",
             [this](const auto& r, const auto&, const auto&) { return list_sessions(r); });
  router.add(http::verb::post, v1 + "/sessions",
             [this](const auto& r, const auto&, const auto&) { return create_session(r); });
  router.add(http::verb::get, v1 + "/sessions/{id}",
             [this](const auto& r, const auto&, const auto& p) { return get_session(r, p); });
  router.add(http::verb::delete_, v1 + "/sessions/{id}",
             [this](const auto& r, const auto&, const auto& p) { return delete_session(r, p); });
  router.add(http::verb::post, v1 + "/sessions/{id}/stop",
             [this](const auto& r, const auto&, const auto& p) { return stop_session(r, p); });
  router.add(http::verb::get, v1 + "/sessions/{id}/frames.csv",
             [this](const auto& r, const auto&, const auto& p) { return session_csv(r, p); });
  router.add(http::verb::get, v1 + "/openapi.yaml",
             [this](const auto& r, const auto&, const auto&) { return openapi(r); });
}

net::Reply Service::health(const net::Request& request) const {
  return ok_json(request, {{"status", "ok"}, {"version", info_.version}});
}

json Service::active_session_json() const {
  const std::optional<std::int64_t> id = recorder_.recording_id();
  if (!id) return nullptr;
  const std::optional<store::SessionInfo> session = store_.get(*id);
  return session ? session_body(*session) : json(nullptr);
}

net::Reply Service::status(const net::Request& request) const {
  const pipeline::LiveStatus live = live_.status();
  const net::Percentiles send = hub_.send_latency().percentiles();
  const store::RecorderCounters recorder = recorder_.counters();
  const capture::SourceInfo& source = live_.source_info();
  json previews = json::object();
  for (std::size_t c = 0; c < preview::kChannelNames.size(); ++c) {
    previews[std::string(preview::kChannelNames[c])] = live.previews_encoded[c];
  }
  json active = nullptr;
  if (const std::optional<std::int64_t> id = recorder_.recording_id()) active = {{"id", *id}};
  return ok_json(
      request,
      {{"source",
        {{"description", source.description},
         {"state", live.state},
         {"connection", source_connection_json()},
         {"error", live.error.empty() ? json(nullptr) : json(live.error)},
         {"fps", source.fps},
         {"width", source.eye_size.width},
         {"height", source.eye_size.height}}},
       {"fps", live.fps},
       {"latency",
        {{"processing",
          latency_json(live.processing_latency.p50_ms, live.processing_latency.p90_ms, live.processing_latency.p99_ms,
                       live.processing_latency.max_ms, live.processing_latency.samples)},
         {"capture_to_send", latency_json(send.p50_ms, send.p90_ms, send.p99_ms, send.max_ms, send.samples)}}},
       {"frames",
        {{"captured", live.frames_captured}, {"processed", live.frames_processed}, {"dropped", live.frames_dropped}}},
       {"previews_encoded", previews},
       {"clients", hub_.clients()},
       {"connections", connections_ ? connections_() : 0},
       {"active_session", active},
       {"recorder",
        {{"frames_written", recorder.frames_written},
         {"frames_dropped", recorder.frames_dropped},
         {"batches", recorder.batches}}},
       {"uptime_s", std::chrono::duration<double>(pipeline::SteadyClock::now() - started_).count()}});
}

net::Reply Service::get_config(const net::Request& request) const {
  return ok_json(request, pipeline::to_json(live_.config()));
}

net::Reply Service::patch_config(const net::Request& request) {
  pipeline::Config patched;
  try {
    patched = pipeline::apply_patch(live_.config(), parse_body(request.body()));
  } catch (const BadRequest& e) {
    return error(request, http::status::bad_request, e.what());
  } catch (const core::InputError& e) {
    return error(request, http::status::bad_request, e.what());
  }
  live_.set_config(patched);
  return ok_json(request, pipeline::to_json(patched));
}

net::Reply Service::list_sessions(const net::Request& request) const {
  json sessions = json::array();
  for (const store::SessionInfo& session : store_.list()) sessions.push_back(session_body(session));
  return ok_json(request, {{"sessions", sessions}});
}

net::Reply Service::create_session(const net::Request& request) {
  store::NewSession session;
  bool record_raw = false;
  try {
    json body = parse_body(request.body());
    if (body.is_object() && body.contains("record_raw")) {
      if (!body["record_raw"].is_boolean()) {
        throw BadRequest("record_raw must be true or false, got " + body["record_raw"].dump());
      }
      record_raw = body["record_raw"].get<bool>();
      body.erase("record_raw");
    }
    session = parse_new_session(body);
  } catch (const BadRequest& e) {
    return error(request, http::status::bad_request, e.what());
  }
  session.source = live_.source_info().description;
  if (record_raw) return create_raw_session(request, session);
  store::SessionInfo created;
  try {
    created = recorder_.start(session);
  } catch (const store::SessionConflict& e) {
    return error(request, http::status::conflict, e.what());
  }
  const json body = session_body(created);
  publish_session_event("started", body);
  net::Response response = net::json_response(http::status::created, body.dump(), request.version());
  response.set(http::field::location, body["links"]["self"].get<std::string>());
  return response;
}

net::Reply Service::get_session(const net::Request& request, const net::PathParams& params) const {
  const std::optional<std::int64_t> id = session_id(params);
  std::optional<store::SessionInfo> session = id ? store_.get(*id) : std::nullopt;
  if (!session) return error(request, http::status::not_found, no_session(params));
  // A running session's summary so far, streamed from its stored frames.
  if (session->state == store::SessionState::kActive) session->summary = store_.summarize(session->id);
  return ok_json(request, session_body(*session));
}

net::Reply Service::stop_session(const net::Request& request, const net::PathParams& params) {
  const std::optional<std::int64_t> id = session_id(params);
  const std::optional<store::SessionInfo> existing = id ? store_.get(*id) : std::nullopt;
  if (!existing) return error(request, http::status::not_found, no_session(params));
  if (existing->state != store::SessionState::kActive) {
    return error(
        request, http::status::conflict,
        "session " + std::to_string(*id) + " is not active (" + std::string(store::name_of(existing->state)) + ")");
  }
  const std::optional<store::SessionInfo> stopped = stop_session_recording(*id);
  if (!stopped) return error(request, http::status::not_found, no_session(params));
  const json body = session_body(*stopped);
  publish_session_event("stopped", body);
  return ok_json(request, body);
}

net::Reply Service::delete_session(const net::Request& request, const net::PathParams& params) {
  const std::optional<std::int64_t> id = session_id(params);
  const std::optional<store::SessionInfo> existing = id ? store_.get(*id) : std::nullopt;
  if (!existing) return error(request, http::status::not_found, no_session(params));
  if (existing->state == store::SessionState::kActive) {
    return error(request, http::status::conflict, "session " + std::to_string(*id) + " is active; stop it first");
  }
  const json body = session_body(*existing);
  store_.remove(*id);
  std::error_code ignored;
  std::filesystem::remove_all(raw_folder(*id), ignored);  // the session's raw recording goes with it
  publish_session_event("deleted", body);
  net::Response response{http::status::no_content, request.version()};
  response.prepare_payload();
  return response;
}

net::Reply Service::session_csv(const net::Request& request, const net::PathParams& params) const {
  const std::optional<std::int64_t> id = session_id(params);
  const std::optional<store::SessionInfo> session = id ? store_.get(*id) : std::nullopt;
  if (!session) return error(request, http::status::not_found, no_session(params));
  net::StreamedReply reply;
  reply.header = http::response<http::empty_body>{http::status::ok, request.version()};
  reply.header.set(http::field::content_type, "text/csv; charset=utf-8");
  reply.header.set(http::field::content_disposition, "attachment; filename=\"" + csv_filename(*session) + "\"");
  reply.header.set(http::field::cache_control, "no-store");
  if (request.method() == http::verb::head) {
    net::Response head{http::status::ok, request.version()};
    for (const auto& field : reply.header) head.set(field.name_string(), field.value());
    return head;
  }
  // One short query per chunk: the session is never loaded whole, and the read lock is not held between writes.
  auto position = std::make_shared<store::CsvPosition>();
  auto header_sent = std::make_shared<bool>(false);
  store::SessionStore& store = store_;
  const std::int64_t session_id_value = session->id;
  reply.next = [&store, session_id_value, position, header_sent](std::string& out) {
    if (!*header_sent) {
      out = core::frame_csv_header() + "\n";
      *header_sent = true;
    }
    store.read_csv_chunk(session_id_value, *position, kCsvChunkBytes, out);
    return !position->done;
  };
  return reply;
}

net::Reply Service::openapi(const net::Request& request) const {
  std::ifstream in(openapi_file_);
  if (!in) return error(request, http::status::not_found, "the OpenAPI document is not installed");
  std::ostringstream text;
  text << in.rdbuf();
  net::Response response{http::status::ok, request.version()};
  response.set(http::field::content_type, "application/yaml");
  response.body() = text.str();
  response.prepare_payload();
  return response;
}

void Service::publish_session_event(std::string_view event, const json& session) {
  hub_.publish_event(std::make_shared<const std::string>(session_message(event, session).dump()));
}

void Service::stop_recording() {
  const std::optional<std::int64_t> id = recorder_.recording_id();
  if (!id) return;
  if (const std::optional<store::SessionInfo> stopped = stop_session_recording(*id)) {
    publish_session_event("stopped", session_body(*stopped));
  }
}

std::filesystem::path Service::raw_folder(std::int64_t id) const {
  return store_.database_file().parent_path() / "recordings" / ("session-" + std::to_string(id));
}

json Service::session_body(const store::SessionInfo& session) const {
  json body = session_json(session);
  const std::filesystem::path folder = raw_folder(session.id);
  body["raw_recording"] = std::filesystem::exists(folder) ? json(folder.string()) : json(nullptr);
  return body;
}

json Service::source_connection_json() const {
  if (!health_) {
    return {{"state", "connected"}, {"error", nullptr}, {"reconnects", 0}, {"corrupt_frames", 0}, {"pairing", nullptr}};
  }
  const capture::HealthSnapshot health = health_->snapshot();
  json pairing = nullptr;
  if (health.pairing) {
    pairing = {{"pairs", health.pairing->pairs},
               {"dropped_left", health.pairing->dropped_left},
               {"dropped_right", health.pairing->dropped_right},
               {"mean_error_ms", 1000.0 * health.pairing->mean_error_s},
               {"max_error_ms", 1000.0 * health.pairing->max_error_s}};
  }
  return {{"state", capture::name_of(health.state)},
          {"error", health.error.empty() ? json(nullptr) : json(health.error)},
          {"reconnects", health.reconnects},
          {"corrupt_frames", health.corrupt_frames},
          {"pairing", pairing}};
}

net::Reply Service::create_raw_session(const net::Request& request, const store::NewSession& session) {
  auto pending = std::make_shared<PendingRaw>();
  pending->session = session;
  std::future<store::SessionInfo> started = pending->started.get_future();
  {
    const std::lock_guard lock(raw_mutex_);
    if (pending_raw_ || raw_ || recorder_.recording_id()) {
      return error(request, http::status::conflict, "a session is already active; stop it first");
    }
    pending_raw_ = pending;
  }
  if (started.wait_for(kRawStartTimeout) != std::future_status::ready) {
    const std::lock_guard lock(raw_mutex_);
    if (pending_raw_ == pending) {
      pending_raw_.reset();
      return error(request, http::status::service_unavailable,
                   "the source delivers no frames (" + std::string(live_.status().state) +
                       "); a raw recording starts with a frame");
    }
  }
  store::SessionInfo created;
  try {
    created = started.get();
  } catch (const store::SessionConflict& e) {
    return error(request, http::status::conflict, e.what());
  } catch (const std::exception& e) {
    return error(request, http::status::internal_server_error, std::string("raw recording: ") + e.what());
  }
  const json body = session_body(created);
  publish_session_event("started", body);
  net::Response response = net::json_response(http::status::created, body.dump(), request.version());
  response.set(http::field::location, body["links"]["self"].get<std::string>());
  return response;
}

bool Service::frame_tap(const core::StereoFrame& frame) {
  const std::lock_guard lock(raw_mutex_);
  bool reset = false;
  if (pending_raw_) {
    const std::shared_ptr<PendingRaw> pending = std::move(pending_raw_);
    pending_raw_.reset();
    try {
      const store::SessionInfo created = recorder_.start(pending->session);
      try {
        const capture::SourceInfo& source = live_.source_info();
        capture::RawRecorderOptions options;
        options.fps = source.fps;
        options.eye_size = source.eye_size;
        options.source = source.description;
        raw_ = std::make_unique<capture::RawRecorder>(raw_folder(created.id), options);
        if (calibration_) stereo::save_calibration(*calibration_, raw_folder(created.id) / "calibration.yml");
      } catch (...) {
        raw_.reset();
        recorder_.stop(created.id);
        throw;
      }
      raw_session_id_ = created.id;
      pending->started.set_value(created);
      reset = true;  // the session's first frame is processed as a replay's first frame is
    } catch (...) {
      pending->started.set_exception(std::current_exception());
    }
  }
  if (raw_) tapped_.push_back(frame);
  return reset;
}

void Service::on_frame(const pipeline::LiveFrame& frame) {
  const std::lock_guard lock(raw_mutex_);
  if (raw_stopping_) return;
  recorder_.add(frame.result);
  // A frame whose processing failed has no result and is not recorded: the recording holds the session's frames.
  while (!tapped_.empty() && tapped_.front().index < frame.result->index) tapped_.pop_front();
  if (raw_ && !tapped_.empty() && tapped_.front().index == frame.result->index) {
    raw_->add(tapped_.front());
    tapped_.pop_front();
  }
}

std::optional<store::SessionInfo> Service::stop_session_recording(std::int64_t id) {
  std::unique_ptr<capture::RawRecorder> raw;
  {
    const std::lock_guard lock(raw_mutex_);
    if (raw_ && raw_session_id_ == id) {
      raw = std::move(raw_);
      raw_stopping_ = true;  // the session and its recording end at the same frame
      tapped_.clear();
    }
  }
  const std::optional<store::SessionInfo> stopped = recorder_.stop(id);
  {
    const std::lock_guard lock(raw_mutex_);
    raw_stopping_ = false;
  }
  if (raw) {
    try {
      const capture::RawRecorderCounters counters = raw->finish();
      spdlog::info("session {}: raw recording of {} frames ({} dropped) in {}", id, counters.frames_written,
                   counters.frames_dropped, raw->folder().string());
    } catch (const std::exception& e) {
      spdlog::error("session {}: raw recording: {}", id, e.what());
    }
  }
  return stopped;
}

}  // namespace smc::api
