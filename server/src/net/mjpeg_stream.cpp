#include "net/mjpeg_stream.h"

#include <boost/asio/post.hpp>
#include <boost/asio/write.hpp>

#include <array>

namespace smc::net {
namespace {

namespace beast = boost::beast;
constexpr std::string_view kBoundary = "stereomocapframe";
constexpr std::string_view kPartEnd = "\r\n";

}  // namespace

MjpegStream::MjpegStream(beast::tcp_stream stream, Hub& hub, const ServerOptions& options,
                         std::unique_ptr<Hub::Slot> slot, preview::Channel channel, double max_fps)
    : stream_(std::move(stream)),
      hub_(hub),
      options_(options),
      slot_(std::move(slot)),
      channel_(channel),
      max_fps_(max_fps) {}

MjpegStream::~MjpegStream() { hub_.remove(this); }

void MjpegStream::start() {
  header_ = "HTTP/1.1 200 OK\r\nServer: stereomocap\r\nContent-Type: multipart/x-mixed-replace; boundary=" +
            std::string(kBoundary) +
            "\r\nCache-Control: no-cache, no-store\r\nPragma: no-cache\r\nConnection: close\r\n\r\n";
  open_ = true;
  writing_ = true;
  stream_.expires_after(options_.stream_write_timeout);
  boost::asio::async_write(stream_, boost::asio::buffer(header_),
                           [self = shared_from_this()](beast::error_code error, std::size_t) {
                             self->writing_ = false;
                             if (error) return self->shut_down();
                             self->write_next();
                           });
  ChannelMask mask;
  mask.set(preview::index_of(channel_));
  hub_.add(shared_from_this(), mask, false);
  watch_ = hub_.watch(channel_, max_fps_);
  if (const std::optional<Snapshot> latest = hub_.latest_preview(channel_)) waiting_ = latest->jpeg;
  watch_for_hang_up();
}

void MjpegStream::watch_for_hang_up() {
  // A pending read keeps the stream alive between images and notices when the viewer goes away; a viewer
  // sends nothing after its request, so anything read is discarded.
  stream_.socket().async_read_some(boost::asio::buffer(discard_),
                                   [self = shared_from_this()](beast::error_code error, std::size_t) {
                                     if (error) return self->shut_down();
                                     self->watch_for_hang_up();
                                   });
}

void MjpegStream::deliver_preview(preview::Channel, const Message& jpeg, const Message&) {
  boost::asio::post(stream_.get_executor(), [self = shared_from_this(), jpeg] {
    if (!self->open_) return;
    self->waiting_ = jpeg;
    self->write_next();
  });
}

void MjpegStream::write_next() {
  if (writing_ || !open_ || !waiting_) return;
  in_flight_ = std::move(waiting_);
  waiting_.reset();
  part_header_ = "--" + std::string(kBoundary) +
                 "\r\nContent-Type: image/jpeg\r\nContent-Length: " + std::to_string(in_flight_->size()) + "\r\n\r\n";
  const std::array<boost::asio::const_buffer, 3> buffers = {
      boost::asio::buffer(part_header_), boost::asio::buffer(*in_flight_), boost::asio::buffer(kPartEnd)};
  writing_ = true;
  stream_.expires_after(options_.stream_write_timeout);
  boost::asio::async_write(stream_, buffers, [self = shared_from_this()](beast::error_code error, std::size_t) {
    self->writing_ = false;
    self->in_flight_.reset();
    if (error) return self->shut_down();
    self->write_next();
  });
}

void MjpegStream::close() {
  boost::asio::post(stream_.get_executor(), [self = shared_from_this()] { self->shut_down(); });
}

void MjpegStream::shut_down() {
  if (!open_ && !slot_) return;
  open_ = false;
  hub_.remove(this);
  watch_.reset();
  waiting_.reset();
  beast::error_code ignored;
  stream_.socket().shutdown(boost::asio::ip::tcp::socket::shutdown_both, ignored);
  stream_.close();
  slot_.reset();
}

}  // namespace smc::net
