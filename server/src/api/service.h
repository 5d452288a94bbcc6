// The live server's application layer: the REST handlers of DESIGN section 5 under /api/v1 (health, status,
// config, sessions, CSV export, the OpenAPI document) and the bridge from the pipeline's fan-out to the network
// hub (frame messages serialized once per frame, previews, watches) and to the session recorder.
// Handlers run on the network threads and only touch the store and the pipeline's thread-safe interface.
// Thread-safety: safe from any thread; connect() once after construction, disconnect() before destruction.
#pragma once

#include <deque>
#include <filesystem>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "api/json_mapping.h"
#include "capture/raw_recorder.h"
#include "capture/source_health.h"
#include "net/hub.h"
#include "net/router.h"
#include "pipeline/live_pipeline.h"
#include "stereo/calibration.h"
#include "store/session_recorder.h"
#include "store/session_store.h"

namespace smc::api {

class Service {
 public:
  Service(pipeline::LivePipeline& live, store::SessionStore& store, store::SessionRecorder& recorder, net::Hub& hub,
          ServerInfo info, std::filesystem::path openapi_file);
  ~Service();
  Service(const Service&) = delete;
  Service& operator=(const Service&) = delete;

  void register_routes(net::Router& router);
  // Subscribes to the pipeline and installs the hub's hello provider and watch factory.
  void connect();
  // Ends the pipeline subscriptions (no more frames reach the hub or the recorder).
  void disconnect();
  // Open TCP connections, for the status (the server knows them).
  void set_connection_counter(std::function<std::size_t()> counter) { connections_ = std::move(counter); }

  // Stops the recording session, if any, and tells the clients (shutdown).
  void stop_recording();
  // A live camera's connection state, for the status and `source` WebSocket events; null for recordings.
  // Call before connect().
  void set_source_health(std::shared_ptr<capture::SourceHealth> health) { health_ = std::move(health); }
  // The rig's calibration, written into each raw recording (calibration.yml) so that it can be processed.
  void set_calibration(stereo::StereoCalibration calibration) { calibration_ = std::move(calibration); }
  // Where session id's raw recording goes (issue 5): DATA/recordings/session-ID.
  std::filesystem::path raw_folder(std::int64_t id) const;

 private:
  net::Reply health(const net::Request& request) const;
  net::Reply status(const net::Request& request) const;
  net::Reply get_config(const net::Request& request) const;
  net::Reply patch_config(const net::Request& request);
  net::Reply list_sessions(const net::Request& request) const;
  net::Reply create_session(const net::Request& request);
  net::Reply get_session(const net::Request& request, const net::PathParams& params) const;
  net::Reply stop_session(const net::Request& request, const net::PathParams& params);
  net::Reply delete_session(const net::Request& request, const net::PathParams& params);
  net::Reply session_csv(const net::Request& request, const net::PathParams& params) const;
  net::Reply openapi(const net::Request& request) const;

  nlohmann::json active_session_json() const;
  // session_json plus raw_recording (the folder, or null).
  nlohmann::json session_body(const store::SessionInfo& session) const;
  // Raw recording of sessions (issue 5). A session with record_raw starts on the processing thread at a frame
  // boundary (frame_tap), so that the session's first frame is the recording's first frame and is processed from
  // a clean state; its raw frames are the inputs of exactly the results handed to the session recorder.
  net::Reply create_raw_session(const net::Request& request, const store::NewSession& session);
  bool frame_tap(const core::StereoFrame& frame);
  void on_frame(const pipeline::LiveFrame& frame);
  // Stops session id (and its raw recording); nullopt when no such session.
  std::optional<store::SessionInfo> stop_session_recording(std::int64_t id);
  nlohmann::json source_connection_json() const;
  void publish_session_event(std::string_view event, const nlohmann::json& session);

  pipeline::LivePipeline& live_;
  store::SessionStore& store_;
  store::SessionRecorder& recorder_;
  net::Hub& hub_;
  const ServerInfo info_;
  const std::filesystem::path openapi_file_;
  const pipeline::SteadyClock::time_point started_ = pipeline::SteadyClock::now();
  std::function<std::size_t()> connections_;
  std::vector<pipeline::Subscription> subscriptions_;
  std::shared_ptr<capture::SourceHealth> health_;
  std::optional<stereo::StereoCalibration> calibration_;

  struct PendingRaw {
    store::NewSession session;
    std::promise<store::SessionInfo> started;
  };
  std::mutex raw_mutex_;  // guards the members below; the processing thread holds it briefly per frame
  std::shared_ptr<PendingRaw> pending_raw_;
  std::unique_ptr<capture::RawRecorder> raw_;
  std::int64_t raw_session_id_ = 0;
  // While raw_ records: the frames handed to processing whose results are not yet published (the first frame
  // after a reset is published with the next).
  std::deque<core::StereoFrame> tapped_;
  bool raw_stopping_ = false;  // a raw session is being stopped: no more frames to the recorder
};

}  // namespace smc::api
