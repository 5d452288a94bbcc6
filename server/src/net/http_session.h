// One HTTP/1.1 connection: reads requests within the header, body and time limits, checks access, and hands
// each to the right place: /ws upgrades to a WsSession, /stream/*.mjpg to an MjpegStream, /stream/*.jpg
// answers one snapshot, /api/ goes to the router (JSON 404 when nothing matches), anything else to the static
// files (plain 404). Keep-alive; streamed replies are written chunk by chunk. Thread-safety: runs on its strand;
// deliver_preview() and close() may be called from any thread.
#pragma once

#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include <memory>
#include <optional>

#include "net/access.h"
#include "net/hub.h"
#include "net/router.h"
#include "net/server_options.h"
#include "net/static_files.h"

namespace smc::net {

// What every connection of one server shares.
struct ServerContext {
  const ServerOptions& options;
  const Router& router;
  Hub& hub;
  const StaticFiles& files;
  const AccessPolicy& access;
};

class HttpSession final : public Client, public std::enable_shared_from_this<HttpSession> {
 public:
  // connection: a token held while the connection is open (the server counts open connections with it).
  HttpSession(boost::asio::ip::tcp::socket socket, const ServerContext& context, std::shared_ptr<void> connection);
  ~HttpSession() override;

  void start();

  void deliver_frame(const Message&, SteadyClock::time_point) override {}
  void deliver_event(const Message&) override {}
  void deliver_preview(preview::Channel channel, const Message& jpeg, const Message& ws_message) override;
  void close() override;

 private:
  void read_next();
  void on_read(boost::beast::error_code error, std::size_t bytes);
  void handle(Request request);
  bool handle_stream(Request& request, const Target& target);
  void send(Response response);
  void send_streamed(StreamedReply reply, bool keep_alive);
  void write_next_chunk();
  void write_last_chunk();
  void answer_snapshot(const Message& jpeg);
  void finish_response(bool close);
  Response error_for(const Request& request, const Target* target, http::status status, std::string_view message) const;

  boost::beast::tcp_stream stream_;
  const ServerContext& context_;
  boost::beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::shared_ptr<Response> response_;
  // A streamed reply in progress.
  std::shared_ptr<http::response<http::empty_body>> stream_header_;
  std::shared_ptr<http::response_serializer<http::empty_body>> stream_serializer_;
  std::function<bool(std::string&)> next_chunk_;
  std::string chunk_;
  bool stream_keep_alive_ = false;
  // A snapshot waiting for the next image of its channel.
  std::optional<preview::Channel> snapshot_channel_;
  std::shared_ptr<void> snapshot_watch_;
  std::unique_ptr<Request> snapshot_request_;
  boost::asio::steady_timer snapshot_timer_;
  std::shared_ptr<void> connection_;
  bool closed_ = false;
};

}  // namespace smc::net
