#include "capture/uvc_devices.h"

#include <cstdio>

#include "capture/uvc_camera.h"
#include "capture/uvc_context.h"

namespace smc::capture {
namespace {

std::string format_name(const uvc_format_desc_t& format) {
  if (format.bDescriptorSubtype == UVC_VS_FORMAT_MJPEG) return "mjpeg";
  std::string fourcc(reinterpret_cast<const char*>(format.fourccFormat), 4);
  for (char& c : fourcc) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return fourcc;
}

std::vector<double> rates_of(const uvc_frame_desc_t& frame) {
  std::vector<double> rates;
  if (frame.intervals != nullptr) {
    for (const uint32_t* interval = frame.intervals; *interval != 0; ++interval) rates.push_back(1e7 / *interval);
  } else if (frame.dwMinFrameInterval != 0) {
    rates.push_back(1e7 / frame.dwMinFrameInterval);
    if (frame.dwMaxFrameInterval != frame.dwMinFrameInterval && frame.dwMaxFrameInterval != 0) {
      rates.push_back(1e7 / frame.dwMaxFrameInterval);
    }
  }
  return rates;
}

void read_modes(uvc_device_t* device, UvcDeviceInfo& info) {
  uvc_device_handle_t* raw = nullptr;
  const uvc_error_t result = uvc_open(device, &raw);
  if (result != UVC_SUCCESS) {
    info.error = uvc::error_of(result, "cannot open").what();
    return;
  }
  const uvc::Handle handle(raw);
  for (const uvc_format_desc_t* format = uvc_get_format_descs(handle.get()); format != nullptr; format = format->next) {
    for (const uvc_frame_desc_t* frame = format->frame_descs; frame != nullptr; frame = frame->next) {
      info.modes.push_back({format_name(*format), cv::Size(frame->wWidth, frame->wHeight), rates_of(*frame)});
    }
  }
}

}  // namespace

std::string UvcDeviceInfo::spec() const { return UvcSelector{vendor_id, product_id, serial}.text(); }

std::vector<UvcDeviceInfo> list_uvc_devices() {
  const uvc::Context context = uvc::open_context();
  uvc_device_t** raw_list = nullptr;
  const uvc_error_t result = uvc_get_device_list(context.get(), &raw_list);
  if (result != UVC_SUCCESS) throw uvc::error_of(result, "cannot list USB devices");
  const uvc::DeviceList list(raw_list);
  std::vector<UvcDeviceInfo> devices;
  for (uvc_device_t** device = list.get(); *device != nullptr; ++device) {
    UvcDeviceInfo info;
    uvc_device_descriptor_t* raw_descriptor = nullptr;
    if (uvc_get_device_descriptor(*device, &raw_descriptor) == UVC_SUCCESS) {
      const uvc::Descriptor descriptor(raw_descriptor);
      info.vendor_id = descriptor->idVendor;
      info.product_id = descriptor->idProduct;
      info.serial = uvc::text_or_empty(descriptor->serialNumber);
      info.manufacturer = uvc::text_or_empty(descriptor->manufacturer);
      info.product = uvc::text_or_empty(descriptor->product);
    }
    info.bus = uvc_get_bus_number(*device);
    info.address = uvc_get_device_address(*device);
    read_modes(*device, info);
    devices.push_back(std::move(info));
  }
  return devices;
}

}  // namespace smc::capture
