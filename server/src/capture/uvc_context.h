// RAII ownership of libuvc objects (context, device reference, device handle, device descriptor) and the
// mapping of libuvc error codes to DeviceError. Internal to the UVC camera and device listing.
// Thread-safety: the wrappers are not thread-safe; a libuvc context may be shared by its devices.
#pragma once

#include <libuvc/libuvc.h>

#include <memory>
#include <string>

#include "capture/device_error.h"

namespace smc::capture::uvc {

struct ContextDeleter {
  void operator()(uvc_context_t* context) const { uvc_exit(context); }
};
struct DeviceDeleter {
  void operator()(uvc_device_t* device) const { uvc_unref_device(device); }
};
struct HandleDeleter {
  void operator()(uvc_device_handle_t* handle) const { uvc_close(handle); }
};
struct DescriptorDeleter {
  void operator()(uvc_device_descriptor_t* descriptor) const { uvc_free_device_descriptor(descriptor); }
};
struct DeviceListDeleter {
  void operator()(uvc_device_t** list) const { uvc_free_device_list(list, 1); }
};

using Context = std::unique_ptr<uvc_context_t, ContextDeleter>;
using Device = std::unique_ptr<uvc_device_t, DeviceDeleter>;
using Handle = std::unique_ptr<uvc_device_handle_t, HandleDeleter>;
using Descriptor = std::unique_ptr<uvc_device_descriptor_t, DescriptorDeleter>;
using DeviceList = std::unique_ptr<uvc_device_t*, DeviceListDeleter>;

inline DeviceFault fault_of(uvc_error_t error) {
  switch (error) {
    case UVC_ERROR_NO_DEVICE:
      return DeviceFault::kDisconnected;
    case UVC_ERROR_NOT_FOUND:
      return DeviceFault::kNotFound;
    case UVC_ERROR_ACCESS:
      return DeviceFault::kAccessDenied;
    case UVC_ERROR_TIMEOUT:
      return DeviceFault::kTimeout;
    case UVC_ERROR_INVALID_MODE:
    case UVC_ERROR_NOT_SUPPORTED:
      return DeviceFault::kUnsupported;
    default:
      return DeviceFault::kIo;
  }
}

inline DeviceError error_of(uvc_error_t error, const std::string& what) {
  std::string message = what + ": " + uvc_strerror(error);
  if (error == UVC_ERROR_ACCESS) message += " (install deploy/udev/70-stereomocap.rules or run as root)";
  return DeviceError(fault_of(error), message);
}

inline Context open_context() {
  uvc_context_t* raw = nullptr;
  const uvc_error_t result = uvc_init(&raw, nullptr);
  if (result != UVC_SUCCESS) throw error_of(result, "libuvc could not start (libusb)");
  return Context(raw);
}

inline std::string text_or_empty(const char* text) { return text == nullptr ? std::string() : std::string(text); }

}  // namespace smc::capture::uvc
