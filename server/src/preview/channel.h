// The preview channels of the live server (issue 3): the rectified left image, the overlay of the model on it,
// the disparity map and the segmentation mask. Ids are the one-byte channel prefix of binary WebSocket
// preview messages (proto/ws/README.md) and index per-channel slots. No OpenCV here: the network layer
// includes it. Thread-safety: constant data.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace smc::preview {

enum class Channel : std::uint8_t { kLeft = 0, kOverlay = 1, kDisparity = 2, kMask = 3 };

inline constexpr int kChannelCount = 4;
inline constexpr std::array<std::string_view, kChannelCount> kChannelNames = {"left", "overlay", "disparity", "mask"};

constexpr std::string_view name_of(Channel channel) { return kChannelNames[static_cast<std::size_t>(channel)]; }
constexpr std::size_t index_of(Channel channel) { return static_cast<std::size_t>(channel); }

constexpr std::optional<Channel> channel_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kChannelNames.size(); ++i) {
    if (kChannelNames[i] == name) return static_cast<Channel>(i);
  }
  return std::nullopt;
}

}  // namespace smc::preview
