#include "capture/recording_format.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/check.h"

namespace smc::capture {
namespace {

using nlohmann::json;

template <typename T>
T required_field(const json& document, const char* field, const std::string& where) {
  if (!document.contains(field)) throw core::InputError(where + ": field \"" + field + "\" is missing");
  try {
    return document.at(field).get<T>();
  } catch (const json::exception&) {
    throw core::InputError(where + ": field \"" + field + "\" has the wrong type (" + document.at(field).dump() + ")");
  }
}

}  // namespace

RecordingInfo load_recording_info(const std::filesystem::path& folder) {
  const RecordingPaths paths{folder};
  const std::string where = paths.metadata().string();
  if (!std::filesystem::is_directory(folder)) {
    throw core::InputError(folder.string() + ": recording folder not found");
  }
  std::ifstream in(paths.metadata());
  if (!in) throw core::InputError(where + ": not found (a recording folder needs recording.json)");
  json document;
  try {
    in >> document;
  } catch (const json::parse_error& e) {
    throw core::InputError(where + ": not valid JSON: " + e.what());
  }
  if (!document.is_object()) throw core::InputError(where + ": must be a JSON object");
  RecordingInfo info;
  info.version = required_field<int>(document, "version", where);
  if (info.version != kRecordingFormatVersion) {
    throw core::InputError(where + ": version must be 1, got " + std::to_string(info.version));
  }
  info.fps = required_field<double>(document, "fps", where);
  if (!(info.fps > 0.0 && info.fps <= 1000.0)) {
    throw core::InputError(where + ": fps must be in (0, 1000], got " + document.at("fps").dump());
  }
  const int width = required_field<int>(document, "width", where);
  const int height = required_field<int>(document, "height", where);
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192) {
    throw core::InputError(where + ": width and height must be in [1, 8192], got " + std::to_string(width) + "x" +
                           std::to_string(height));
  }
  info.eye_size = cv::Size(width, height);
  info.layout = required_field<std::string>(document, "layout", where);
  if (info.layout != "side-by-side") {
    throw core::InputError(where + ": layout must be \"side-by-side\", got \"" + info.layout + "\"");
  }
  info.video = required_field<std::string>(document, "video", where);
  if (info.video.empty() || info.video.find("..") != std::string::npos || info.video.front() == '/') {
    throw core::InputError(where + ": video must name a file inside the recording folder, got \"" + info.video + "\"");
  }
  if (document.contains("source") && document["source"].is_string()) info.source = document["source"];
  if (document.contains("frames") && document["frames"].is_number_integer()) info.frames = document["frames"];
  return info;
}

void save_recording_info(const RecordingInfo& info, const std::filesystem::path& folder) {
  const json document = {{"version", info.version},        {"fps", info.fps},       {"width", info.eye_size.width},
                         {"height", info.eye_size.height}, {"layout", info.layout}, {"video", info.video},
                         {"source", info.source},          {"frames", info.frames}};
  std::ofstream out(RecordingPaths{folder}.metadata());
  if (!out) throw core::InputError(RecordingPaths{folder}.metadata().string() + ": cannot be written");
  out << document.dump(2) << "\n";
}

std::vector<double> load_timestamps(const std::filesystem::path& folder) {
  const std::filesystem::path path = RecordingPaths{folder}.timestamps();
  std::vector<double> times;
  std::ifstream in(path);
  if (!in) return times;
  std::string line;
  std::getline(in, line);
  if (line.rfind("frame,time_s", 0) != 0) {
    throw core::InputError(path.string() + ": header must be \"frame,time_s\", got \"" + line + "\"");
  }
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    std::istringstream row(line);
    long long frame = -1;
    char comma = 0;
    double time_s = 0;
    if (!(row >> frame >> comma >> time_s) || comma != ',' || !std::isfinite(time_s)) {
      throw core::InputError(path.string() + ":" + std::to_string(line_number) + ": expected \"frame,time_s\", got \"" +
                             line + "\"");
    }
    if (frame != static_cast<long long>(times.size())) {
      throw core::InputError(path.string() + ":" + std::to_string(line_number) + ": frame must be " +
                             std::to_string(times.size()) + ", got " + std::to_string(frame));
    }
    if (!times.empty() && time_s < times.back()) {
      throw core::InputError(path.string() + ":" + std::to_string(line_number) + ": time_s must not decrease");
    }
    times.push_back(time_s);
  }
  return times;
}

void save_timestamps(const std::vector<double>& times_s, const std::filesystem::path& folder) {
  const std::filesystem::path path = RecordingPaths{folder}.timestamps();
  std::ofstream out(path);
  if (!out) throw core::InputError(path.string() + ": cannot be written");
  out << "frame,time_s\n";
  char buffer[64];
  for (std::size_t i = 0; i < times_s.size(); ++i) {
    std::snprintf(buffer, sizeof buffer, "%zu,%.6f\n", i, times_s[i]);
    out << buffer;
  }
}

}  // namespace smc::capture
