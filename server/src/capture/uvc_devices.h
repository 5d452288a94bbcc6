// Lists the USB Video Class cameras attached (`stereomocap devices`, issue 5): VID:PID, serial, name, bus
// address and the modes each offers (format, size, frame rates). Opening a camera to read its modes can fail
// (permissions, busy); the entry then says why instead of listing modes.
// Thread-safety: stateless function (its own libuvc context).
#pragma once

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace smc::capture {

struct UvcMode {
  std::string format;  // "mjpeg", "yuyv", or the four-character code of another uncompressed format
  cv::Size size;       // the whole frame (a side-by-side camera: both eyes)
  std::vector<double> fps;
};

struct UvcDeviceInfo {
  int vendor_id = 0, product_id = 0;
  std::string serial, manufacturer, product;
  int bus = 0, address = 0;
  std::vector<UvcMode> modes;
  std::string error;         // why the modes could not be read, empty otherwise
  std::string spec() const;  // "uvc:VID:PID[:SERIAL]"
};

// Throws capture::DeviceError when libusb cannot start.
std::vector<UvcDeviceInfo> list_uvc_devices();

}  // namespace smc::capture
