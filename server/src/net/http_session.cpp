#include "net/http_session.h"

#include <boost/asio/dispatch.hpp>
#include <boost/asio/post.hpp>
#include <boost/beast/websocket.hpp>

#include "net/mjpeg_stream.h"
#include "net/target.h"
#include "net/ws_session.h"

namespace smc::net {
namespace {

namespace beast = boost::beast;

// A cached preview younger than this answers a snapshot at once.
constexpr auto kFreshSnapshot = std::chrono::milliseconds(500);
constexpr auto kSnapshotWait = std::chrono::seconds(3);
constexpr std::string_view kStreamPrefix = "/stream/";

bool is_api(std::string_view path) { return path == "/api" || path.substr(0, 5) == "/api/"; }

bool known_method(http::verb method) {
  switch (method) {
    case http::verb::get:
    case http::verb::head:
    case http::verb::post:
    case http::verb::patch:
    case http::verb::delete_:
      return true;
    default:
      return false;
  }
}

}  // namespace

HttpSession::HttpSession(boost::asio::ip::tcp::socket socket, const ServerContext& context,
                         std::shared_ptr<void> connection)
    : stream_(std::move(socket)),
      context_(context),
      snapshot_timer_(stream_.get_executor()),
      connection_(std::move(connection)) {}

HttpSession::~HttpSession() { context_.hub.remove(this); }

void HttpSession::start() {
  boost::asio::dispatch(stream_.get_executor(), [self = shared_from_this()] { self->read_next(); });
}

void HttpSession::read_next() {
  parser_.emplace();
  parser_->header_limit(context_.options.max_header_bytes);
  parser_->body_limit(context_.options.max_body_bytes);
  stream_.expires_after(context_.options.request_timeout);
  http::async_read(stream_, buffer_, *parser_, beast::bind_front_handler(&HttpSession::on_read, shared_from_this()));
}

Response HttpSession::error_for(const Request& request, const Target* target, http::status status,
                                std::string_view message) const {
  const bool api = target == nullptr || is_api(target->path);
  Response response = api ? json_error(status, error_code_of(status), message, request.version())
                          : plain_response(status, std::string(message) + "\n", request.version());
  response.keep_alive(request.keep_alive());
  return response;
}

void HttpSession::on_read(beast::error_code error, std::size_t) {
  if (error == http::error::end_of_stream || error == beast::error::timeout ||
      error == boost::asio::error::operation_aborted || closed_) {
    finish_response(true);
    return;
  }
  if (error) {
    // The request could not be read whole: answer once and close, since the stream position is lost.
    http::status status = http::status::bad_request;
    std::string message = "malformed request: " + error.message();
    if (error == http::error::body_limit) {
      status = http::status::payload_too_large;
      message = "request body larger than " + std::to_string(context_.options.max_body_bytes) + " bytes";
    } else if (error == http::error::header_limit) {
      status = http::status::request_header_fields_too_large;
      message = "request header larger than " + std::to_string(context_.options.max_header_bytes) + " bytes";
    }
    Response response = json_error(status, error_code_of(status), message);
    response.keep_alive(false);
    send(std::move(response));
    return;
  }
  handle(parser_->release());
}

void HttpSession::handle(Request request) {
  const std::optional<Target> target = parse_target(std::string_view(request.target().data(), request.target().size()));
  if (!target || !is_safe_path(target->path)) {
    const Target shown{target ? target->path : std::string(request.target()), {}};
    return send(error_for(request, &shown, http::status::bad_request, "target refused: " + shown.path));
  }
  if (!known_method(request.method())) {
    Response response = error_for(request, &*target, http::status::method_not_allowed,
                                  "method " + std::string(request.method_string()) + " is not supported");
    response.set(http::field::allow, "GET, HEAD, POST, PATCH, DELETE");
    return send(std::move(response));
  }
  if (!context_.access.allows(request, *target)) {
    // The web app's page still loads (as a 401) and asks for the token; data stays behind it.
    const bool file_get = request.method() == http::verb::get || request.method() == http::verb::head;
    const bool file_path =
        !is_api(target->path) && target->path != "/ws" && target->path.substr(0, kStreamPrefix.size()) != kStreamPrefix;
    if (file_get && file_path) {
      if (std::optional<Response> file = context_.files.serve_without_token(request, target->path)) {
        file->keep_alive(request.keep_alive());
        return send(std::move(*file));
      }
    }
    Response response =
        json_error(http::status::unauthorized, "unauthorized",
                   "a valid token is required: Authorization: Bearer TOKEN or ?token=TOKEN", request.version());
    response.set(http::field::www_authenticate, "Bearer");
    response.keep_alive(request.keep_alive());
    return send(std::move(response));
  }
  if (target->path == "/ws") {
    if (!beast::websocket::is_upgrade(request)) {
      return send(error_for(request, nullptr, http::status::bad_request, "/ws expects a WebSocket upgrade"));
    }
    std::unique_ptr<Hub::Slot> slot = context_.hub.reserve();
    if (!slot) return send(error_for(request, nullptr, http::status::service_unavailable, "too many clients"));
    std::make_shared<WsSession>(stream_.release_socket(), context_.hub, context_.options, std::move(slot))
        ->start(std::move(request));
    return;
  }
  if (target->path.substr(0, kStreamPrefix.size()) == kStreamPrefix) {
    if (handle_stream(request, *target)) return;
  }
  if (is_api(target->path)) {
    std::optional<Reply> reply;
    try {
      reply = context_.router.route(request, *target);
    } catch (const std::exception& e) {
      return send(error_for(request, nullptr, http::status::internal_server_error, e.what()));
    }
    if (!reply) return send(error_for(request, &*target, http::status::not_found, "no such endpoint: " + target->path));
    if (Response* response = std::get_if<Response>(&*reply)) {
      response->keep_alive(request.keep_alive());
      if (request.method() == http::verb::head) response->body().clear();
      return send(std::move(*response));
    }
    return send_streamed(std::move(std::get<StreamedReply>(*reply)), request.keep_alive());
  }
  if (request.method() != http::verb::get && request.method() != http::verb::head) {
    return send(error_for(request, &*target, http::status::method_not_allowed, "only GET and HEAD serve files"));
  }
  if (std::optional<Response> file = context_.files.serve(request, target->path)) {
    file->keep_alive(request.keep_alive());
    return send(std::move(*file));
  }
  send(error_for(request, &*target, http::status::not_found, "not found: " + target->path));
}

bool HttpSession::handle_stream(Request& request, const Target& target) {
  const std::string_view name = std::string_view(target.path).substr(kStreamPrefix.size());
  const std::size_t dot = name.rfind('.');
  if (dot == std::string_view::npos) return false;
  const std::optional<preview::Channel> channel = preview::channel_from_name(name.substr(0, dot));
  const std::string_view extension = name.substr(dot);
  if (!channel || (extension != ".mjpg" && extension != ".jpg")) return false;
  if (request.method() != http::verb::get && request.method() != http::verb::head) {
    send(error_for(request, &target, http::status::method_not_allowed, "streams answer GET only"));
    return true;
  }
  double max_fps = 0.0;
  if (const auto fps = target.query.find("fps"); fps != target.query.end()) {
    char* end = nullptr;
    max_fps = std::strtod(fps->second.c_str(), &end);
    if (end == fps->second.c_str() || *end != '\0' || !(max_fps >= 0 && max_fps <= 60)) {
      send(error_for(request, &target, http::status::bad_request, "fps must be a number in [0, 60]"));
      return true;
    }
  }
  if (extension == ".mjpg") {
    std::unique_ptr<Hub::Slot> slot = context_.hub.reserve();
    if (!slot) {
      send(error_for(request, &target, http::status::service_unavailable, "too many clients"));
      return true;
    }
    std::make_shared<MjpegStream>(std::move(stream_), context_.hub, context_.options, std::move(slot), *channel,
                                  max_fps)
        ->start();
    return true;
  }
  const std::optional<Snapshot> latest = context_.hub.latest_preview(*channel);
  snapshot_request_ = std::make_unique<Request>(std::move(request));
  if (latest && SteadyClock::now() - latest->captured < kFreshSnapshot) {
    answer_snapshot(latest->jpeg);
    return true;
  }
  // Nobody watched this channel lately: ask for it, answer with the next image or 503 after a while.
  snapshot_channel_ = *channel;
  ChannelMask mask;
  mask.set(preview::index_of(*channel));
  context_.hub.add(shared_from_this(), mask, false);
  snapshot_watch_ = context_.hub.watch(*channel, 0.0);
  snapshot_timer_.expires_after(kSnapshotWait);
  snapshot_timer_.async_wait([self = shared_from_this()](beast::error_code error) {
    if (error || !self->snapshot_channel_) return;
    self->snapshot_channel_.reset();
    self->snapshot_watch_.reset();
    self->context_.hub.remove(self.get());
    self->send(self->error_for(*self->snapshot_request_, nullptr, http::status::service_unavailable,
                               "no preview image arrived in time"));
  });
  return true;
}

void HttpSession::deliver_preview(preview::Channel channel, const Message& jpeg, const Message&) {
  boost::asio::post(stream_.get_executor(), [self = shared_from_this(), channel, jpeg] {
    if (!self->snapshot_channel_ || *self->snapshot_channel_ != channel) return;
    self->snapshot_channel_.reset();
    self->snapshot_watch_.reset();
    self->snapshot_timer_.cancel();
    self->context_.hub.remove(self.get());
    self->answer_snapshot(jpeg);
  });
}

void HttpSession::answer_snapshot(const Message& jpeg) {
  Response response{http::status::ok, snapshot_request_->version()};
  response.set(http::field::content_type, "image/jpeg");
  response.set(http::field::cache_control, "no-store");
  response.body() = *jpeg;
  response.prepare_payload();
  if (snapshot_request_->method() == http::verb::head) response.body().clear();
  response.keep_alive(snapshot_request_->keep_alive());
  send(std::move(response));
}

void HttpSession::send(Response response) {
  response.set(http::field::server, "stereomocap");
  response_ = std::make_shared<Response>(std::move(response));
  stream_.expires_after(context_.options.stream_write_timeout);
  http::async_write(stream_, *response_, [self = shared_from_this()](beast::error_code error, std::size_t) {
    const bool close = error || self->response_->need_eof();
    self->response_.reset();
    self->finish_response(close);
  });
}

void HttpSession::send_streamed(StreamedReply reply, bool keep_alive) {
  stream_header_ = std::make_shared<http::response<http::empty_body>>(std::move(reply.header));
  stream_header_->set(http::field::server, "stereomocap");
  stream_header_->chunked(true);
  stream_header_->keep_alive(keep_alive);
  stream_keep_alive_ = keep_alive;
  next_chunk_ = std::move(reply.next);
  stream_serializer_ = std::make_shared<http::response_serializer<http::empty_body>>(*stream_header_);
  stream_.expires_after(context_.options.stream_write_timeout);
  http::async_write_header(stream_, *stream_serializer_,
                           [self = shared_from_this()](beast::error_code error, std::size_t) {
                             if (error) return self->finish_response(true);
                             self->write_next_chunk();
                           });
}

void HttpSession::write_next_chunk() {
  chunk_.clear();
  bool more = false;
  try {
    more = next_chunk_(chunk_);
  } catch (const std::exception&) {
    // The status line is gone already: ending the connection without the last chunk tells the client.
    return finish_response(true);
  }
  if (chunk_.empty()) {
    if (!more) return write_last_chunk();
    // An empty chunk would end the body; ask for the next one.
    boost::asio::post(stream_.get_executor(), [self = shared_from_this()] { self->write_next_chunk(); });
    return;
  }
  stream_.expires_after(context_.options.stream_write_timeout);
  boost::asio::async_write(stream_, http::make_chunk(boost::asio::buffer(chunk_)),
                           [self = shared_from_this(), more](beast::error_code error, std::size_t) {
                             if (error) return self->finish_response(true);
                             if (more) return self->write_next_chunk();
                             self->write_last_chunk();
                           });
}

void HttpSession::write_last_chunk() {
  stream_.expires_after(context_.options.stream_write_timeout);
  boost::asio::async_write(stream_, http::make_chunk_last(),
                           [self = shared_from_this()](beast::error_code error, std::size_t) {
                             self->next_chunk_ = nullptr;
                             self->stream_serializer_.reset();
                             self->stream_header_.reset();
                             self->finish_response(error || !self->stream_keep_alive_);
                           });
}

void HttpSession::finish_response(bool close) {
  if (close || closed_) {
    beast::error_code ignored;
    stream_.socket().shutdown(boost::asio::ip::tcp::socket::shutdown_send, ignored);
    stream_.close();
    return;
  }
  read_next();
}

void HttpSession::close() {
  boost::asio::post(stream_.get_executor(), [self = shared_from_this()] {
    self->closed_ = true;
    self->snapshot_timer_.cancel();
    beast::error_code ignored;
    self->stream_.socket().shutdown(boost::asio::ip::tcp::socket::shutdown_both, ignored);
  });
}

}  // namespace smc::net
