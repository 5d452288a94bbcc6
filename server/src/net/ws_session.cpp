#include "net/ws_session.h"

#include <spdlog/spdlog.h>
#include <boost/asio/dispatch.hpp>
#include <boost/asio/post.hpp>
#include <nlohmann/json.hpp>

namespace smc::net {
namespace {

namespace beast = boost::beast;
namespace websocket = beast::websocket;

constexpr std::size_t kMaxQueuedEvents = 32;
constexpr double kMaxPreviewFps = 60.0;

}  // namespace

WsSession::WsSession(boost::asio::ip::tcp::socket socket, Hub& hub, const ServerOptions& options,
                     std::unique_ptr<Hub::Slot> slot)
    : ws_(std::move(socket)), hub_(hub), options_(options), slot_(std::move(slot)) {}

WsSession::~WsSession() { hub_.remove(this); }

void WsSession::start(Request request) {
  beast::get_lowest_layer(ws_).expires_never();  // the websocket's own timeouts take over
  websocket::stream_base::timeout timeout = websocket::stream_base::timeout::suggested(beast::role_type::server);
  timeout.idle_timeout = options_.ws_idle_timeout;
  timeout.keep_alive_pings = true;
  ws_.set_option(timeout);
  ws_.set_option(websocket::stream_base::decorator(
      [](websocket::response_type& response) { response.set(http::field::server, "stereomocap"); }));
  ws_.read_message_max(options_.max_ws_message_bytes);
  ws_.async_accept(request, beast::bind_front_handler(&WsSession::on_accept, shared_from_this()));
}

void WsSession::on_accept(beast::error_code error) {
  if (error) return;
  open_ = true;
  hub_.add(shared_from_this(), {}, true);
  if (Message hello = hub_.hello()) enqueue_event(std::move(hello));
  read_next();
}

void WsSession::read_next() {
  ws_.async_read(read_buffer_, beast::bind_front_handler(&WsSession::on_read, shared_from_this()));
}

void WsSession::on_read(beast::error_code error, std::size_t) {
  if (error) {
    // message_too_big ends the connection with close code 1009 (Beast sends it); anything else is a hang-up.
    shut_down();
    return;
  }
  if (ws_.got_text()) {
    handle_text(beast::buffers_to_string(read_buffer_.data()));
  } else {
    send_error("bad_message", "binary messages are not accepted");
  }
  read_buffer_.consume(read_buffer_.size());
  read_next();
}

void WsSession::handle_text(std::string_view text) {
  const nlohmann::json message = nlohmann::json::parse(text, nullptr, false);
  if (message.is_discarded() || !message.is_object()) {
    send_error("bad_message", "a message must be a JSON object");
    return;
  }
  const auto type = message.find("type");
  if (type == message.end() || !type->is_string()) {
    send_error("bad_message", "type must be a string");
    return;
  }
  if (*type != "subscribe") {
    send_error("unknown_type", "unknown message type " + type->dump() + "; expected \"subscribe\"");
    return;
  }
  const auto names = message.find("channels");
  if (names == message.end() || !names->is_array()) {
    send_error("bad_message", "channels must be an array of channel names");
    return;
  }
  double max_fps = 0.0;
  if (const auto fps = message.find("max_fps"); fps != message.end()) {
    if (!fps->is_number() || fps->get<double>() < 0 || fps->get<double>() > kMaxPreviewFps) {
      send_error("bad_message", "max_fps must be a number in [0, 60], got " + fps->dump());
      return;
    }
    max_fps = fps->get<double>();
  }
  ChannelMask wanted;
  for (const nlohmann::json& name : *names) {
    const std::optional<preview::Channel> channel =
        name.is_string() ? preview::channel_from_name(name.get<std::string>()) : std::nullopt;
    if (!channel) {
      send_error("bad_message", "unknown channel " + name.dump() + "; expected left, overlay, disparity or mask");
      return;
    }
    wanted.set(preview::index_of(*channel));
  }
  // A subscribe message replaces the previous subscription.
  for (std::size_t c = 0; c < channels_.size(); ++c) {
    ChannelState& state = channels_[c];
    const bool changed = state.subscribed != wanted[c] || (wanted[c] && state.max_fps != max_fps);
    state.subscribed = wanted[c];
    state.max_fps = max_fps;
    if (!state.subscribed) state.waiting.reset();
    if (changed) state.watch = state.subscribed ? hub_.watch(static_cast<preview::Channel>(c), max_fps) : nullptr;
  }
  hub_.set_channels(this, wanted);
}

void WsSession::send_error(std::string_view code, std::string_view message) {
  const nlohmann::json error = {{"type", "error"}, {"error", {{"code", code}, {"message", message}}}};
  enqueue_event(std::make_shared<const std::string>(error.dump()));
}

void WsSession::deliver_frame(const Message& message, SteadyClock::time_point captured) {
  boost::asio::post(ws_.get_executor(), [self = shared_from_this(), message, captured] {
    if (!self->open_) return;
    if (self->frames_.size() >= self->options_.ws_frame_queue) self->frames_.pop_front();
    self->frames_.push_back({message, false, true, captured});
    self->write_next();
  });
}

void WsSession::deliver_event(const Message& message) {
  boost::asio::post(ws_.get_executor(), [self = shared_from_this(), message] { self->enqueue_event(message); });
}

void WsSession::enqueue_event(Message message) {
  if (!open_) return;
  if (events_.size() >= kMaxQueuedEvents) events_.pop_front();
  events_.push_back({std::move(message), false, false, {}});
  write_next();
}

void WsSession::deliver_preview(preview::Channel channel, const Message&, const Message& ws_message) {
  boost::asio::post(ws_.get_executor(), [self = shared_from_this(), channel, ws_message] {
    ChannelState& state = self->channels_[preview::index_of(channel)];
    if (!self->open_ || !state.subscribed) return;
    state.waiting = ws_message;
    self->write_next();
  });
}

void WsSession::write_next() {
  if (writing_ || !open_) return;
  // Events first (hello, session changes, errors), then the newest frames, then one preview per channel in turn.
  std::optional<Outgoing> next;
  if (!events_.empty()) {
    next = std::move(events_.front());
    events_.pop_front();
  } else if (!frames_.empty()) {
    next = std::move(frames_.front());
    frames_.pop_front();
  } else {
    const SteadyClock::time_point now = SteadyClock::now();
    for (std::size_t i = 0; i < channels_.size() && !next; ++i) {
      ChannelState& state = channels_[(next_channel_ + i) % channels_.size()];
      if (!state.waiting) continue;
      // The client's own cap; the pipeline encodes at the fastest watcher's rate.
      const double interval_ms = state.max_fps > 0 ? 900.0 / state.max_fps : 0.0;
      if (std::chrono::duration<double, std::milli>(now - state.last_sent).count() < interval_ms) continue;
      state.last_sent = now;
      next = Outgoing{std::move(state.waiting), true, false, {}};
      state.waiting.reset();
      next_channel_ = (next_channel_ + i + 1) % channels_.size();
    }
  }
  if (!next) return;
  in_flight_ = std::move(*next);
  writing_ = true;
  ws_.binary(in_flight_.binary);
  ws_.async_write(boost::asio::buffer(*in_flight_.data),
                  [self = shared_from_this()](beast::error_code error, std::size_t) { self->on_write(error); });
}

void WsSession::on_write(beast::error_code error) {
  writing_ = false;
  if (error) {
    shut_down();
    return;
  }
  if (closed_) {
    send_close();
    return;
  }
  if (in_flight_.is_frame) {
    hub_.send_latency().add(
        std::chrono::duration<double, std::milli>(SteadyClock::now() - in_flight_.captured).count());
  }
  in_flight_ = {};
  write_next();
}

void WsSession::close() {
  boost::asio::post(ws_.get_executor(), [self = shared_from_this()] {
    if (!self->open_ || self->closed_) return;
    self->closed_ = true;
    self->open_ = false;
    self->hub_.remove(self.get());
    // One write at a time, close frames included: a pending write sends the close frame when it completes.
    if (!self->writing_) self->send_close();
  });
}

void WsSession::send_close() {
  // The websocket's handshake timeout bounds how long the close handshake may take.
  ws_.async_close(websocket::close_code::going_away,
                  [self = shared_from_this()](beast::error_code) { self->shut_down(); });
}

void WsSession::shut_down() {
  open_ = false;
  hub_.remove(this);
  for (ChannelState& state : channels_) {
    state.watch.reset();
    state.waiting.reset();
  }
  events_.clear();
  frames_.clear();
  beast::error_code ignored;
  beast::get_lowest_layer(ws_).socket().close(ignored);
  slot_.reset();
}

}  // namespace smc::net
