// The hub: client limit, fan-out of one shared message to interested clients only, previews with the channel
// byte, snapshots, and close_all.
#include <gtest/gtest.h>

#include "net/hub.h"

namespace smc::net {
namespace {

class RecordingClient final : public Client {
 public:
  void deliver_frame(const Message& message, SteadyClock::time_point) override { frames.push_back(message); }
  void deliver_event(const Message& message) override { events.push_back(message); }
  void deliver_preview(preview::Channel channel, const Message& jpeg, const Message& ws) override {
    previews.emplace_back(channel, jpeg, ws);
  }
  void close() override { ++closes; }

  std::vector<Message> frames, events;
  std::vector<std::tuple<preview::Channel, Message, Message>> previews;
  int closes = 0;
};

TEST(Hub, ReservesUpToTheLimit) {
  Hub hub(2);
  std::unique_ptr<Hub::Slot> a = hub.reserve(), b = hub.reserve();
  EXPECT_TRUE(a && b);
  EXPECT_FALSE(hub.reserve());
  EXPECT_EQ(hub.clients(), 2u);
  a.reset();
  EXPECT_TRUE(hub.reserve());
}

TEST(Hub, SharesOneMessageWithEveryFrameClient) {
  Hub hub(10);
  auto a = std::make_shared<RecordingClient>(), b = std::make_shared<RecordingClient>();
  auto mjpeg = std::make_shared<RecordingClient>();
  hub.add(a, {}, true);
  hub.add(b, {}, true);
  hub.add(mjpeg, {}, false);
  const Message message = std::make_shared<const std::string>("{\"type\":\"frame\"}");
  hub.publish_frame(message, SteadyClock::now());
  ASSERT_EQ(a->frames.size(), 1u);
  ASSERT_EQ(b->frames.size(), 1u);
  EXPECT_EQ(a->frames[0].get(), message.get());  // the same buffer, not a copy
  EXPECT_EQ(b->frames[0].get(), message.get());
  EXPECT_TRUE(mjpeg->frames.empty());
  EXPECT_EQ(hub.frames_published(), 1u);
}

TEST(Hub, PreviewsGoToSubscribersWithTheChannelByte) {
  Hub hub(10);
  auto overlay = std::make_shared<RecordingClient>(), none = std::make_shared<RecordingClient>();
  ChannelMask mask;
  mask.set(preview::index_of(preview::Channel::kOverlay));
  hub.add(overlay, mask, true);
  hub.add(none, {}, true);
  const Message jpeg = std::make_shared<const std::string>("\xFF\xD8jpeg");
  hub.publish_preview(preview::Channel::kOverlay, jpeg, SteadyClock::now());
  hub.publish_preview(preview::Channel::kMask, jpeg, SteadyClock::now());
  ASSERT_EQ(overlay->previews.size(), 1u);
  EXPECT_TRUE(none->previews.empty());
  const std::string& ws = *std::get<2>(overlay->previews[0]);
  EXPECT_EQ(ws[0], '\x01');
  EXPECT_EQ(ws.substr(1), *jpeg);
  ASSERT_TRUE(hub.latest_preview(preview::Channel::kMask));
  EXPECT_EQ(hub.latest_preview(preview::Channel::kMask)->jpeg.get(), jpeg.get());
  EXPECT_FALSE(hub.latest_preview(preview::Channel::kLeft));
}

TEST(Hub, ForgetsRemovedAndDestroyedClients) {
  Hub hub(10);
  auto kept = std::make_shared<RecordingClient>();
  hub.add(kept, {}, true);
  {
    auto gone = std::make_shared<RecordingClient>();
    hub.add(gone, {}, true);
  }
  auto removed = std::make_shared<RecordingClient>();
  hub.add(removed, {}, true);
  hub.remove(removed.get());
  hub.publish_event(std::make_shared<const std::string>("{}"));
  EXPECT_EQ(kept->events.size(), 1u);
  EXPECT_TRUE(removed->events.empty());
}

TEST(Hub, CloseAllAsksEveryClientAndWaitsForTheSlots) {
  Hub hub(10);
  auto client = std::make_shared<RecordingClient>();
  hub.add(client, {}, true);
  std::unique_ptr<Hub::Slot> slot = hub.reserve();
  EXPECT_FALSE(hub.close_all(std::chrono::milliseconds(50)));  // the slot is still held
  EXPECT_EQ(client->closes, 1);
  slot.reset();
  EXPECT_TRUE(hub.close_all(std::chrono::milliseconds(50)));
}

}  // namespace
}  // namespace smc::net
