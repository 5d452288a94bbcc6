// The live server's application layer: the REST handlers of DESIGN section 5 under /api/v1 (health, status,
// config, sessions, CSV export, the OpenAPI document) and the bridge from the pipeline's fan-out to the network
// hub (frame messages serialized once per frame, previews, watches) and to the session recorder.
// Handlers run on the network threads and only touch the store and the pipeline's thread-safe interface.
// Thread-safety: safe from any thread; connect() once after construction, disconnect() before destruction.
#pragma once

#include <filesystem>
#include <functional>
#include <vector>

#include "api/json_mapping.h"
#include "net/hub.h"
#include "net/router.h"
#include "pipeline/live_pipeline.h"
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
};

}  // namespace smc::api
