// The JSON of the network interface (DESIGN section 5; schemas in proto/ws/*.schema.json and proto/openapi.yaml):
// WebSocket `hello`, `frame`, `session` and `error` messages, the REST bodies of sessions and status, and the
// validation of client bodies with errors naming the field. Numbers that are not known (NaN) are null.
// Thread-safety: stateless functions.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "capture/stereo_source.h"
#include "core/result.h"
#include "pipeline/live_pipeline.h"
#include "store/session_store.h"

namespace smc::api {

inline constexpr const char* kApiPrefix = "/api/v1";

// Client input that does not fit the interface; the message names the field (REST answers 400).
class BadRequest : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What the hello message tells about the server beyond the source.
struct ServerInfo {
  std::string version;
  nlohmann::json calibration;  // calibration_summary()
};

// Steady-clock time as nanoseconds since the clock's epoch (CLOCK_MONOTONIC on Linux, so a client on the same
// machine can measure latency against its own monotonic clock).
std::int64_t steady_ns(pipeline::SteadyClock::time_point time);
// The wall-clock time of a steady-clock time point, in milliseconds since the Unix epoch (microsecond resolution),
// so that a browser can measure capture-to-display latency against `performance.timeOrigin + performance.now()`.
// Reads both clocks now: the result moves if the wall clock is set between capture and this call.
double unix_ms(pipeline::SteadyClock::time_point time);

nlohmann::json person_json(const core::PersonResult& person);
nlohmann::json frame_message(const pipeline::LiveFrame& frame);
nlohmann::json hello_message(const ServerInfo& server, const capture::SourceInfo& source,
                             const nlohmann::json& active_session);
nlohmann::json session_message(std::string_view event, const nlohmann::json& session);
nlohmann::json error_message(std::string_view code, std::string_view message);

// ISO 8601 UTC with milliseconds: "2026-12-13T13:55:57.123Z".
std::string iso8601_utc(std::int64_t unix_ms);
nlohmann::json session_json(const store::SessionInfo& session);

// POST /sessions body: {"name": string (1..200), "athlete"?: string, "notes"?: string}; throws BadRequest.
store::NewSession parse_new_session(const nlohmann::json& body);
// Parses a request body as JSON; throws BadRequest("request body is not valid JSON: ...").
nlohmann::json parse_body(const std::string& body);

// A filename made from the session: "session-3-morning-run.csv".
std::string csv_filename(const store::SessionInfo& session);

}  // namespace smc::api
