// `stereomocap serve [--source SPEC] [--listen ADDR:PORT] [--data DIR] [--token T] [--config FILE]`: the live
// server of DESIGN sections 1 and 5. Plays the source at its native rate through the pipeline and serves the
// web app, REST, WebSocket and MJPEG on one port; prints the URL to open as soon as it listens. SIGINT/SIGTERM
// finish the active session's writes, close the clients and exit 0.
#include <spdlog/spdlog.h>
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>

#include <csignal>
#include <cstdlib>
#include <iostream>
#include <regex>

#include "api/service.h"
#include "app/live_source.h"
#include "app/verbs.h"
#include "capture/recording_format.h"
#include "capture/source_spec.h"
#include "core/check.h"
#include "net/server.h"
#include "pipeline/frame_processor.h"
#include "pipeline/live_pipeline.h"
#include "stereo/rectification.h"
#include "store/session_recorder.h"
#include "synth/synth.h"

namespace smc::app {
namespace {

struct ServeArgs {
  std::string source = "recording";
  std::string listen = "127.0.0.1:8080";
  std::optional<std::filesystem::path> data, config;
  std::string process_size;  // --process-size WxH
  std::optional<std::string> token;
  CameraFlags camera;
};

struct Listen {
  std::string address;
  unsigned short port = 0;
};

Listen parse_listen(const std::string& text) {
  static const std::regex kListen(R"(^(\[([0-9a-fA-F:.]+)\]|([0-9.]+)):(\d{1,5})$)");
  std::smatch match;
  if (!std::regex_match(text, match, kListen) || std::stoi(match[4]) > 65535) {
    throw core::InputError("--listen must be ADDR:PORT (for example 127.0.0.1:8080 or [::1]:8080), got \"" + text +
                           "\"");
  }
  return {match[2].matched ? match[2].str() : match[3].str(), static_cast<unsigned short>(std::stoi(match[4]))};
}

std::filesystem::path default_data_folder() {
  if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg != nullptr && *xdg != '\0') {
    return std::filesystem::path(xdg) / "stereomocap";
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    return std::filesystem::path(home) / ".local" / "share" / "stereomocap";
  }
  throw core::InputError("--data is required: neither XDG_DATA_HOME nor HOME is set");
}

struct OpenedSource {
  std::unique_ptr<capture::StereoSource> source;
  stereo::StereoCalibration calibration;
  std::int64_t loop_frames = 0;  // frames per pass of the loop (0: unknown)
  bool live = false;             // a camera: not paced by timestamps
  std::shared_ptr<capture::SourceHealth> health;
};

// Recordings and synthetic scenes loop; a camera needs --calibration and reconnects by itself (issue 5).
OpenedSource open_source(const std::string& text, const CameraFlags& camera) {
  CaptureSource opened = open_capture_source(text, camera, {true, true, capture::ColorMode::kGray});
  return {std::move(opened.source), std::move(*opened.calibration), opened.loop_frames, opened.live,
          std::move(opened.health)};
}

nlohmann::json calibration_summary(const stereo::StereoCalibration& calibration) {
  const stereo::RectifiedGeometry geometry = stereo::compute_rectified_geometry(calibration);
  return {{"image_size", {calibration.image_size.width, calibration.image_size.height}},
          {"baseline_m", geometry.baseline_m},
          {"focal_px", geometry.focal_px},
          {"cx", geometry.cx},
          {"cy", geometry.cy},
          {"rms_px", calibration.rms_px >= 0 ? nlohmann::json(calibration.rms_px) : nlohmann::json(nullptr)}};
}

std::string url_of(const net::Server& server, const std::string& listen_address) {
  const auto endpoint = server.local_endpoint();
  std::string host = listen_address;
  if (host == "0.0.0.0") host = "127.0.0.1";  // any address: this machine's own is one that works
  if (host == "::") host = "::1";
  if (endpoint.address().is_v6()) host = "[" + host + "]";
  std::string url = "http://" + host + ":" + std::to_string(endpoint.port()) + "/";
  if (server.access().token_required()) url += "?token=" + server.access().token();
  return url;
}

int run_serve(const ServeArgs& args) {
  const Listen listen = parse_listen(args.listen);
  pipeline::Config config = args.config ? pipeline::load_config_file(*args.config) : pipeline::Config{};
  apply_process_size(args.process_size, config);
  OpenedSource opened = open_source(args.source, args.camera);
  const capture::SourceInfo source_info = opened.source->info();

  store::SessionStore store(args.data ? *args.data : default_data_folder());
  for (const std::int64_t id : store.interrupted_on_open()) {
    spdlog::warn("session {} was left unfinished by the last run; marked interrupted, frames kept", id);
  }
  store::SessionRecorder recorder(store);
  pipeline::LiveOptions live_options;
  live_options.loop_frames = opened.loop_frames;
  live_options.real_time = !opened.live;
  pipeline::LivePipeline live(std::move(opened.source), pipeline::frame_pipeline_factory(opened.calibration), config,
                              live_options);

  net::ServerOptions options;
  options.address = listen.address;
  options.port = listen.port;
  options.web_root = SMC_WEB_ROOT;
  options.token = args.token.value_or("");
  boost::system::error_code ignored;
  if (options.token.empty() && !net::is_loopback(boost::asio::ip::make_address(listen.address, ignored))) {
    options.token = net::generate_token();
  }
  net::Hub hub(options.max_clients);
  net::Router router;
  api::Service service(live, store, recorder, hub, {SMC_VERSION, calibration_summary(opened.calibration)},
                       std::filesystem::path(SMC_PROTO_DIR) / "openapi.yaml");
  service.set_source_health(opened.health);
  service.set_calibration(opened.calibration);
  service.register_routes(router);
  service.connect();
  net::Server server(options, router, hub);
  service.set_connection_counter([&server] { return server.connections(); });

  // Signals are taken on their own io_context on this thread: no handler state is global.
  boost::asio::io_context signals_io;
  boost::asio::signal_set signals(signals_io, SIGINT, SIGTERM);
  int received = 0;
  signals.async_wait([&](const boost::system::error_code& error, int signal) {
    if (!error) received = signal;
  });

  server.start();
  live.start();
  std::cout << "stereomocap " << SMC_VERSION << " serving " << source_info.description << " ("
            << source_info.eye_size.width << "x" << source_info.eye_size.height << " at " << source_info.fps
            << " frames/s)\n"
            << "open " << url_of(server, listen.address) << std::endl;

  signals_io.run();
  spdlog::info("signal {}: stopping", received);
  live.stop();
  service.stop_recording();  // the active session's frames are committed and it is finished
  server.stop();
  service.disconnect();
  return 0;
}

}  // namespace

Verb add_serve_verb(CLI::App& app) {
  auto args = std::make_shared<ServeArgs>();
  CLI::App* command = app.add_subcommand("serve", "Serve live results to browsers: web app, REST, WebSocket, MJPEG");
  command
      ->add_option("--source", args->source,
                   "recording[:PATH] (default: the bundled recording), synthetic:SCENARIO, uvc[:VID:PID[:SERIAL]], "
                   "uvc-pair:A,B, v4l2:/dev/videoN")
      ->capture_default_str();
  command->add_option("--listen", args->listen, "ADDR:PORT to listen on (port 0: any free port)")
      ->capture_default_str();
  command->add_option("--data", args->data,
                      "Folder of the session database (default $XDG_DATA_HOME/stereomocap or "
                      "~/.local/share/stereomocap)");
  command->add_option("--token", args->token,
                      "Access token required on a non-loopback address (default: a random one, printed)");
  command->add_option("--config", args->config, "JSON configuration file")->check(CLI::ExistingFile);
  add_camera_flags(*command, args->camera, true);  // --size, --fps, --format, --calibration for a camera
  add_process_size_option(command, args->process_size);
  return {command, [args] { return run_serve(*args); }};
}

}  // namespace smc::app
