// One WebSocket client of /ws (DESIGN section 5): sends `hello` on connect, then every `frame` message and
// `session` event, and the binary previews of the channels it subscribed to ({"type":"subscribe",
// "channels":[...], "max_fps":N}). One write in flight; waiting messages are a small bounded queue of frames
// (oldest dropped), a small queue of events, and one latest-wins slot per preview channel, so a stalled
// client loses old frames and previews and never grows memory. Beast's idle timeout with keep-alive pings
// drops a client that stops reading. Thread-safety: runs on its strand; deliver_*() and close() may be called
// from any thread.
#pragma once

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include <array>
#include <deque>
#include <memory>

#include "net/http_types.h"
#include "net/hub.h"
#include "net/server_options.h"

namespace smc::net {

class WsSession final : public Client, public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(boost::asio::ip::tcp::socket socket, Hub& hub, const ServerOptions& options,
            std::unique_ptr<Hub::Slot> slot);
  ~WsSession() override;

  // Completes the handshake of the upgrade request, then sends hello and starts reading.
  void start(Request request);

  void deliver_frame(const Message& message, SteadyClock::time_point captured) override;
  void deliver_event(const Message& message) override;
  void deliver_preview(preview::Channel channel, const Message& jpeg, const Message& ws_message) override;
  void close() override;

 private:
  struct Outgoing {
    Message data;
    bool binary = false;
    bool is_frame = false;
    SteadyClock::time_point captured;
  };
  struct ChannelState {
    bool subscribed = false;
    double max_fps = 0;  // 0: every preview
    SteadyClock::time_point last_sent;
    std::shared_ptr<void> watch;
    Message waiting;  // latest wins
  };

  void on_accept(boost::beast::error_code error);
  void read_next();
  void on_read(boost::beast::error_code error, std::size_t bytes);
  void handle_text(std::string_view text);
  void send_error(std::string_view code, std::string_view message);
  void enqueue_event(Message message);
  void write_next();
  void on_write(boost::beast::error_code error);
  void send_close();
  void shut_down();

  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
  Hub& hub_;
  const ServerOptions& options_;
  std::unique_ptr<Hub::Slot> slot_;
  boost::beast::flat_buffer read_buffer_;
  std::deque<Outgoing> events_, frames_;
  std::array<ChannelState, preview::kChannelCount> channels_;
  std::size_t next_channel_ = 0;  // round robin over preview slots
  Outgoing in_flight_;
  bool writing_ = false, open_ = false, closed_ = false;
};

}  // namespace smc::net
