#include "net/hub.h"

namespace smc::net {

void Hub::set_watch_factory(WatchFactory factory) {
  const std::lock_guard lock(mutex_);
  watch_factory_ = std::move(factory);
}

void Hub::set_hello_provider(HelloProvider provider) {
  const std::lock_guard lock(mutex_);
  hello_provider_ = std::move(provider);
}

Message Hub::hello() const {
  HelloProvider provider;
  {
    const std::lock_guard lock(mutex_);
    provider = hello_provider_;
  }
  return provider ? provider() : nullptr;
}

std::shared_ptr<void> Hub::watch(preview::Channel channel, double max_fps) const {
  WatchFactory factory;
  {
    const std::lock_guard lock(mutex_);
    factory = watch_factory_;
  }
  return factory ? factory(channel, max_fps) : nullptr;
}

std::vector<std::shared_ptr<Client>> Hub::targets(const std::function<bool(const Entry&)>& wanted) const {
  std::vector<std::shared_ptr<Client>> result;
  const std::lock_guard lock(mutex_);
  result.reserve(clients_.size());
  for (const auto& [key, entry] : clients_) {
    if (!wanted(entry)) continue;
    if (std::shared_ptr<Client> client = entry.client.lock()) result.push_back(std::move(client));
  }
  return result;
}

void Hub::publish_frame(const Message& message, SteadyClock::time_point captured) {
  ++frames_published_;
  for (const auto& client : targets([](const Entry& e) { return e.frames; })) client->deliver_frame(message, captured);
}

void Hub::publish_event(const Message& message) {
  for (const auto& client : targets([](const Entry& e) { return e.frames; })) client->deliver_event(message);
}

void Hub::publish_preview(preview::Channel channel, const Message& jpeg, SteadyClock::time_point captured) {
  const std::size_t c = preview::index_of(channel);
  {
    const std::lock_guard lock(mutex_);
    latest_[c] = Snapshot{jpeg, captured};
  }
  const std::vector<std::shared_ptr<Client>> clients = targets([c](const Entry& e) { return e.channels[c]; });
  if (clients.empty()) return;
  // The WebSocket form, built once for all: one byte of channel id, then the JPEG (proto/ws/README.md).
  auto ws_message = std::make_shared<std::string>();
  ws_message->reserve(jpeg->size() + 1);
  ws_message->push_back(static_cast<char>(c));
  ws_message->append(*jpeg);
  const Message shared = std::move(ws_message);
  for (const auto& client : clients) client->deliver_preview(channel, jpeg, shared);
}

std::optional<Snapshot> Hub::latest_preview(preview::Channel channel) const {
  const std::lock_guard lock(mutex_);
  return latest_[preview::index_of(channel)];
}

Hub::Slot::~Slot() {
  {
    const std::lock_guard lock(hub_->mutex_);
    --hub_->reserved_;
  }
  hub_->released_.notify_all();
}

std::unique_ptr<Hub::Slot> Hub::reserve() {
  const std::lock_guard lock(mutex_);
  if (reserved_ >= max_clients_) return nullptr;
  ++reserved_;
  return std::make_unique<Slot>(*this);
}

std::size_t Hub::clients() const {
  const std::lock_guard lock(mutex_);
  return reserved_;
}

void Hub::add(const std::shared_ptr<Client>& client, ChannelMask channels, bool frames) {
  const std::lock_guard lock(mutex_);
  clients_[client.get()] = Entry{client, channels, frames};
}

void Hub::set_channels(const Client* client, ChannelMask channels) {
  const std::lock_guard lock(mutex_);
  const auto found = clients_.find(client);
  if (found != clients_.end()) found->second.channels = channels;
}

void Hub::remove(const Client* client) {
  const std::lock_guard lock(mutex_);
  clients_.erase(client);
}

bool Hub::close_all(std::chrono::milliseconds timeout) {
  for (const auto& client : targets([](const Entry&) { return true; })) client->close();
  std::unique_lock lock(mutex_);
  return released_.wait_for(lock, timeout, [&] { return reserved_ == 0; });
}

}  // namespace smc::net
