// A list of callbacks that one producer thread calls in turn (the live pipeline's fan-out), with RAII
// subscriptions. Calls run under the list's lock, so when a Subscription is destroyed its callback is not
// running and never runs again; a callback must therefore be short (post work elsewhere) and must not
// subscribe or unsubscribe. Thread-safety: safe from any thread.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>

namespace smc::pipeline {

class Subscription {
 public:
  Subscription() = default;
  explicit Subscription(std::function<void()> cancel) : cancel_(std::move(cancel)) {}
  ~Subscription() { reset(); }
  Subscription(Subscription&& other) noexcept : cancel_(std::exchange(other.cancel_, nullptr)) {}
  Subscription& operator=(Subscription&& other) noexcept {
    if (this != &other) {
      reset();
      cancel_ = std::exchange(other.cancel_, nullptr);
    }
    return *this;
  }
  Subscription(const Subscription&) = delete;
  Subscription& operator=(const Subscription&) = delete;
  void reset() {
    if (cancel_) std::exchange(cancel_, nullptr)();
  }

 private:
  std::function<void()> cancel_;
};

template <typename Event>
class Subscribers {
 public:
  using Callback = std::function<void(const Event&)>;

  // The list must outlive the returned subscription.
  Subscription add(Callback callback) {
    const std::lock_guard lock(mutex_);
    const std::uint64_t id = next_id_++;
    callbacks_.emplace(id, std::move(callback));
    return Subscription([this, id] {
      const std::lock_guard unlock(mutex_);
      callbacks_.erase(id);
    });
  }

  void publish(const Event& event) {
    const std::lock_guard lock(mutex_);
    for (auto& [id, callback] : callbacks_) callback(event);
  }

  std::size_t size() const {
    const std::lock_guard lock(mutex_);
    return callbacks_.size();
  }

 private:
  mutable std::mutex mutex_;
  std::uint64_t next_id_ = 0;
  std::map<std::uint64_t, Callback> callbacks_;
};

}  // namespace smc::pipeline
