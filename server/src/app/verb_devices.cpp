// `stereomocap devices [--json]`: the USB Video Class cameras attached, with VID:PID, serial, name, bus
// address and modes (issue 5), and the V4L2 device nodes. With none attached it says so and exits 0.
#include <nlohmann/json.hpp>

#include <iostream>

#include "app/verbs.h"
#include "capture/device_error.h"
#include "capture/uvc_devices.h"

namespace smc::app {
namespace {

std::string hex4(int value) {
  char text[8];
  std::snprintf(text, sizeof text, "%04x", value & 0xffff);
  return text;
}

std::vector<std::string> v4l2_nodes() {
  std::vector<std::string> nodes;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/dev", error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("video", 0) == 0) nodes.push_back(entry.path().string());
  }
  std::sort(nodes.begin(), nodes.end());
  return nodes;
}

nlohmann::json to_json(const capture::UvcDeviceInfo& device) {
  nlohmann::json modes = nlohmann::json::array();
  for (const capture::UvcMode& mode : device.modes) {
    modes.push_back(
        {{"format", mode.format}, {"width", mode.size.width}, {"height", mode.size.height}, {"fps", mode.fps}});
  }
  return {{"spec", device.spec()},
          {"vid", hex4(device.vendor_id)},
          {"pid", hex4(device.product_id)},
          {"serial", device.serial},
          {"manufacturer", device.manufacturer},
          {"product", device.product},
          {"bus", device.bus},
          {"address", device.address},
          {"modes", modes},
          {"error", device.error.empty() ? nlohmann::json(nullptr) : nlohmann::json(device.error)}};
}

void print(const capture::UvcDeviceInfo& device) {
  std::cout << device.spec() << "  " << hex4(device.vendor_id) << ":" << hex4(device.product_id) << "  serial "
            << (device.serial.empty() ? "-" : device.serial) << "  " << device.manufacturer << " " << device.product
            << "  (bus " << device.bus << ", address " << device.address << ")\n";
  if (!device.error.empty()) std::cout << "    modes unknown: " << device.error << "\n";
  for (const capture::UvcMode& mode : device.modes) {
    std::cout << "    " << mode.format << " " << mode.size.width << "x" << mode.size.height << " @";
    for (const double fps : mode.fps) std::cout << " " << fps;
    std::cout << " fps" << (mode.size.width >= 2 * mode.size.height * 4 / 3 ? "  (side by side?)" : "") << "\n";
  }
}

int run_devices(bool json) {
  std::vector<capture::UvcDeviceInfo> devices;
  std::string usb_error;
  try {
    devices = capture::list_uvc_devices();
  } catch (const capture::DeviceError& e) {
    usb_error = e.what();  // no USB at all (a container): still report plainly
  }
  const std::vector<std::string> nodes = v4l2_nodes();
  if (json) {
    nlohmann::json list = nlohmann::json::array();
    for (const capture::UvcDeviceInfo& device : devices) list.push_back(to_json(device));
    std::cout << nlohmann::json{{"uvc", list},
                                {"v4l2", nodes},
                                {"usb_error", usb_error.empty() ? nlohmann::json(nullptr) : nlohmann::json(usb_error)}}
                     .dump(2)
              << "\n";
    return 0;
  }
  if (devices.empty()) {
    std::cout << "no UVC cameras attached" << (usb_error.empty() ? "" : " (" + usb_error + ")") << "\n";
  }
  for (const capture::UvcDeviceInfo& device : devices) print(device);
  if (nodes.empty()) {
    std::cout << "no V4L2 devices (/dev/video*)\n";
  } else {
    std::cout << "V4L2 devices (--source v4l2:PATH):";
    for (const std::string& node : nodes) std::cout << " " << node;
    std::cout << "\n";
  }
  return 0;
}

}  // namespace

Verb add_devices_verb(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand("devices", "List attached USB (UVC) and V4L2 cameras and their modes");
  command->add_flag("--json", *json, "Print JSON");
  return {command, [json] { return run_devices(*json); }};
}

}  // namespace smc::app
