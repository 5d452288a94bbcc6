// Device and runtime faults of live cameras (DESIGN section 7, third kind of error): a typed code such as
// disconnected or timeout, shown to the user as an event while the server stays up. Distinct from
// core::InputError (bad user input) and core::CheckFailure (broken invariant). Thread-safety: a value.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace smc::capture {

enum class DeviceFault {
  kNotFound,      // no such camera attached
  kDisconnected,  // the camera went away (unplugged, USB reset)
  kTimeout,       // no frame within the expected time
  kAccessDenied,  // permissions (see deploy/udev)
  kUnsupported,   // the camera cannot deliver the asked mode
  kCorruptFrame,  // a frame that cannot be decoded or has the wrong size
  kIo,            // any other transfer fault
};

constexpr std::string_view name_of(DeviceFault fault) {
  switch (fault) {
    case DeviceFault::kNotFound:
      return "not_found";
    case DeviceFault::kDisconnected:
      return "disconnected";
    case DeviceFault::kTimeout:
      return "timeout";
    case DeviceFault::kAccessDenied:
      return "access_denied";
    case DeviceFault::kUnsupported:
      return "unsupported";
    case DeviceFault::kCorruptFrame:
      return "corrupt_frame";
    case DeviceFault::kIo:
      return "io";
  }
  return "io";
}

class DeviceError : public std::runtime_error {
 public:
  DeviceError(DeviceFault fault, const std::string& message) : std::runtime_error(message), fault_(fault) {}
  DeviceFault fault() const { return fault_; }

 private:
  DeviceFault fault_;
};

}  // namespace smc::capture
