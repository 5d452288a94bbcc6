#include "net/server.h"

#include <spdlog/spdlog.h>
#include <boost/asio/strand.hpp>

#include <stdexcept>

namespace smc::net {
namespace {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

tcp::endpoint endpoint_of(const ServerOptions& options) {
  boost::system::error_code error;
  const asio::ip::address address = asio::ip::make_address(options.address, error);
  if (error) throw std::runtime_error("--listen " + options.address + ": not an IP address");
  return {address, options.port};
}

}  // namespace

Server::Server(ServerOptions options, const Router& router, Hub& hub)
    : options_(std::move(options)),
      work_(asio::make_work_guard(io_)),
      acceptor_(io_),
      endpoint_(endpoint_of(options_)),
      access_(endpoint_.address(), options_.token),
      files_(options_.web_root),
      hub_(hub),
      context_{options_, router, hub_, files_, access_},
      connections_(std::make_shared<std::atomic<std::size_t>>(0)) {
  boost::system::error_code error;
  const std::string where = "--listen " + options_.address + ":" + std::to_string(options_.port);
  acceptor_.open(endpoint_.protocol(), error);
  if (!error) acceptor_.set_option(asio::socket_base::reuse_address(true), error);
  if (!error) acceptor_.bind(endpoint_, error);
  if (!error) acceptor_.listen(asio::socket_base::max_listen_connections, error);
  if (error) throw std::runtime_error(where + ": " + error.message());
  endpoint_ = acceptor_.local_endpoint();
  if (access_.token_required() && access_.token().empty()) {
    throw std::runtime_error(where + ": a token is required on a non-loopback address");
  }
}

Server::~Server() { stop(); }

void Server::start() {
  accept_next();
  for (int i = 0; i < std::max(options_.io_threads, 1); ++i) {
    threads_.emplace_back([this] {
      try {
        io_.run();
      } catch (const std::exception& e) {
        // A handler threw: log and keep the others serving (the failing connection is gone).
        spdlog::error("network thread: {}", e.what());
      }
    });
  }
}

void Server::accept_next() {
  acceptor_.async_accept(asio::make_strand(io_), [this](boost::system::error_code error, tcp::socket socket) {
    if (error) {
      if (error != asio::error::operation_aborted) accept_next();
      return;
    }
    if (connections_->load() >= options_.max_connections) {
      boost::system::error_code ignored;
      socket.close(ignored);  // past the limit: refuse before reading anything
    } else {
      connections_->fetch_add(1);
      std::shared_ptr<void> token(nullptr, [counter = connections_](void*) { counter->fetch_sub(1); });
      std::make_shared<HttpSession>(std::move(socket), context_, std::move(token))->start();
    }
    accept_next();
  });
}

void Server::stop(std::chrono::milliseconds timeout) {
  if (stopped_) return;
  stopped_ = true;
  asio::post(io_, [this] {
    boost::system::error_code ignored;
    acceptor_.close(ignored);
  });
  if (!hub_.close_all(timeout)) spdlog::warn("server: some clients did not close in time");
  work_.reset();
  io_.stop();
  for (std::thread& thread : threads_) thread.join();
  threads_.clear();
}

}  // namespace smc::net
