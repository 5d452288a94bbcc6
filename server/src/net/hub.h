// The fan-out between the pipeline's threads and the network sessions (DESIGN section 7): a producer hands a
// message serialized once (shared_ptr<const std::string>) and the hub gives each interested client a pointer to
// it; clients queue it on their own strand, so publishing costs the producer one post per client and never
// waits for a socket. Also counts clients against the limit, keeps the newest JPEG of each preview channel for
// snapshots, asks the pipeline to encode a channel while someone watches it (through the watch factory), and
// measures capture-to-send latency. Thread-safety: safe from any thread.
#pragma once

#include <array>
#include <atomic>
#include <bitset>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include "net/latency_stats.h"
#include "preview/channel.h"

namespace smc::net {

using SteadyClock = std::chrono::steady_clock;
using Message = std::shared_ptr<const std::string>;
using ChannelMask = std::bitset<preview::kChannelCount>;

// A network session that receives published messages. Implementations post to their strand and return.
class Client {
 public:
  virtual ~Client() = default;
  virtual void deliver_frame(const Message& message, SteadyClock::time_point captured) = 0;
  virtual void deliver_event(const Message& message) = 0;
  // jpeg: the image; ws_message: the same with the one-byte channel prefix of WebSocket preview messages.
  virtual void deliver_preview(preview::Channel channel, const Message& jpeg, const Message& ws_message) = 0;
  // Ends the session from any thread (shutdown).
  virtual void close() = 0;
};

struct Snapshot {
  Message jpeg;
  SteadyClock::time_point captured;
};

class Hub {
 public:
  // Starts encoding a channel at up to max_fps while the returned token lives.
  using WatchFactory = std::function<std::shared_ptr<void>(preview::Channel, double max_fps)>;
  using HelloProvider = std::function<Message()>;

  explicit Hub(std::size_t max_clients) : max_clients_(max_clients) {}

  void set_watch_factory(WatchFactory factory);
  void set_hello_provider(HelloProvider provider);
  Message hello() const;
  std::shared_ptr<void> watch(preview::Channel channel, double max_fps) const;

  // Producers (pipeline threads).
  void publish_frame(const Message& message, SteadyClock::time_point captured);
  void publish_event(const Message& message);
  void publish_preview(preview::Channel channel, const Message& jpeg, SteadyClock::time_point captured);
  std::optional<Snapshot> latest_preview(preview::Channel channel) const;

  // A reserved client place; released when destroyed.
  class Slot {
   public:
    explicit Slot(Hub& hub) : hub_(&hub) {}
    ~Slot();
    Slot(const Slot&) = delete;
    Slot& operator=(const Slot&) = delete;

   private:
    Hub* hub_;
  };
  // nullptr when the hub is at its client limit (the caller answers 503).
  std::unique_ptr<Slot> reserve();
  std::size_t clients() const;

  // Registers a client for frames and events, and for the previews of channels (update with set_channels).
  void add(const std::shared_ptr<Client>& client, ChannelMask channels, bool frames);
  void set_channels(const Client* client, ChannelMask channels);
  void remove(const Client* client);

  // Closes every client and waits until all slots were released or the timeout passed; true when all left.
  bool close_all(std::chrono::milliseconds timeout);

  LatencyStats& send_latency() { return send_latency_; }
  std::uint64_t frames_published() const { return frames_published_.load(); }

 private:
  struct Entry {
    std::weak_ptr<Client> client;
    ChannelMask channels;
    bool frames = false;
  };
  std::vector<std::shared_ptr<Client>> targets(const std::function<bool(const Entry&)>& wanted) const;

  const std::size_t max_clients_;
  mutable std::mutex mutex_;
  std::condition_variable released_;
  std::size_t reserved_ = 0;
  std::map<const Client*, Entry> clients_;
  std::array<std::optional<Snapshot>, preview::kChannelCount> latest_;
  WatchFactory watch_factory_;
  HelloProvider hello_provider_;
  LatencyStats send_latency_;
  std::atomic<std::uint64_t> frames_published_{0};
};

}  // namespace smc::net
