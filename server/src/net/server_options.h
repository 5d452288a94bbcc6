// The limits and settings of the network server (issue 3, "Access and limits"). Thread-safety: a value.
#pragma once

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <string>

namespace smc::net {

struct ServerOptions {
  std::string address = "127.0.0.1";
  unsigned short port = 8080;  // 0: any free port
  std::string token;           // required from clients when the address is not loopback
  std::filesystem::path web_root;
  int io_threads = 2;
  std::size_t max_body_bytes = 64 * 1024;         // 413 beyond
  std::uint32_t max_header_bytes = 8 * 1024;      // 431 beyond
  std::chrono::seconds request_timeout{15};       // to receive a whole request, and idle keep-alive
  std::size_t max_ws_message_bytes = 4096;        // client text messages
  std::chrono::seconds ws_idle_timeout{10};       // a client that neither reads nor answers pings is dropped
  std::size_t ws_frame_queue = 8;                 // frame messages waiting per client; older ones are dropped
  std::size_t max_clients = 100;                  // WebSocket and MJPEG clients together; 503 beyond
  std::size_t max_connections = 512;              // TCP connections; closed at once beyond
  std::chrono::seconds stream_write_timeout{10};  // MJPEG, CSV: one write may take this long
};

}  // namespace smc::net
