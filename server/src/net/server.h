// The network server: one port for HTTP/1.1 and WebSocket (DESIGN section 5), a small pool of io_context
// threads that only do network work (vision runs on the pipeline's threads), an acceptor that refuses
// connections past the limit, and a graceful stop that closes every client. Thread-safety: start() and stop()
// from one thread; the rest is safe from any thread.
#pragma once

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>

#include <atomic>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "net/access.h"
#include "net/http_session.h"
#include "net/hub.h"
#include "net/router.h"
#include "net/server_options.h"
#include "net/static_files.h"

namespace smc::net {

class Server {
 public:
  // Binds and listens; throws std::runtime_error naming the address when it cannot.
  Server(ServerOptions options, const Router& router, Hub& hub);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  void start();
  // Stops accepting, closes clients (waiting up to timeout for them to go), stops the io threads.
  void stop(std::chrono::milliseconds timeout = std::chrono::milliseconds(2000));

  boost::asio::ip::tcp::endpoint local_endpoint() const { return endpoint_; }
  const AccessPolicy& access() const { return access_; }
  std::size_t connections() const { return connections_->load(); }
  const ServerOptions& options() const { return options_; }

 private:
  void accept_next();

  const ServerOptions options_;
  boost::asio::io_context io_;
  std::optional<boost::asio::executor_work_guard<boost::asio::io_context::executor_type>> work_;
  boost::asio::ip::tcp::acceptor acceptor_;
  boost::asio::ip::tcp::endpoint endpoint_;
  const AccessPolicy access_;
  const StaticFiles files_;
  Hub& hub_;
  const ServerContext context_;
  std::shared_ptr<std::atomic<std::size_t>> connections_;
  std::vector<std::thread> threads_;
  bool stopped_ = false;
};

}  // namespace smc::net
