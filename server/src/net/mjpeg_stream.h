// One MJPEG viewer of /stream/{channel}.mjpg: a multipart/x-mixed-replace response whose parts are the newest
// JPEGs of one preview channel, so an <img> tag, VLC or ffmpeg can watch. One write in flight and a latest-wins
// slot: a slow viewer skips images; a viewer whose write stalls past the write timeout is dropped.
// Thread-safety: runs on its strand; deliver_*() and close() may be called from any thread.
#pragma once

#include <boost/beast/core.hpp>

#include <array>
#include <memory>
#include <string>

#include "net/hub.h"
#include "net/server_options.h"

namespace smc::net {

class MjpegStream final : public Client, public std::enable_shared_from_this<MjpegStream> {
 public:
  MjpegStream(boost::beast::tcp_stream stream, Hub& hub, const ServerOptions& options, std::unique_ptr<Hub::Slot> slot,
              preview::Channel channel, double max_fps);
  ~MjpegStream() override;

  // Writes the response header, then images as they come.
  void start();

  void deliver_frame(const Message&, SteadyClock::time_point) override {}
  void deliver_event(const Message&) override {}
  void deliver_preview(preview::Channel channel, const Message& jpeg, const Message& ws_message) override;
  void close() override;

 private:
  void write_next();
  void watch_for_hang_up();
  void shut_down();

  boost::beast::tcp_stream stream_;
  Hub& hub_;
  const ServerOptions& options_;
  std::unique_ptr<Hub::Slot> slot_;
  const preview::Channel channel_;
  const double max_fps_;
  std::shared_ptr<void> watch_;
  std::string header_;
  std::string part_header_;
  Message waiting_, in_flight_;
  std::array<char, 256> discard_{};
  bool writing_ = false, open_ = false;
};

}  // namespace smc::net
