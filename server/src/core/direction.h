// The five movement directions of report 3.4 ("Movement Direction"), classified from the 3D track of the
// centre of mass. Names are the fixed strings of the CSV and the WebSocket protocol (DESIGN section 4).
// In the rectified left camera frame (x right, y down, z forward): left_to_right is x increasing (the person
// crosses the image from its left to its right), front_to_back is z increasing (walking away from the
// camera), back_to_front is z decreasing (walking toward it). Thread-safety: stateless.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace smc::core {

enum class Direction : std::uint8_t { kStationary, kFrontToBack, kBackToFront, kLeftToRight, kRightToLeft };

inline constexpr std::array<std::string_view, 5> kDirectionNames = {"stationary", "front_to_back", "back_to_front",
                                                                    "left_to_right", "right_to_left"};

constexpr std::string_view name_of(Direction d) { return kDirectionNames[static_cast<std::size_t>(d)]; }
// Walking parallel to the image plane (the camera sees the person from the side).
constexpr bool is_lateral(Direction d) { return d == Direction::kLeftToRight || d == Direction::kRightToLeft; }
std::optional<Direction> direction_from_name(std::string_view name);

}  // namespace smc::core
