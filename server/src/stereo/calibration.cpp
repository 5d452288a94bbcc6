#include "stereo/calibration.h"

#include <opencv2/core/persistence.hpp>

#include <cmath>
#include <sstream>

#include "core/check.h"

namespace smc::stereo {
namespace {

std::string shape_of(const cv::Mat& m) {
  std::ostringstream text;
  if (m.empty()) {
    text << "missing";
  } else {
    text << m.rows << "x" << m.cols;
  }
  return text.str();
}

void check_matrix(std::vector<std::string>& errors, const char* name, const cv::Mat& m, int rows, int cols) {
  if (m.rows != rows || m.cols != cols) {
    std::ostringstream text;
    text << name << " must be " << rows << "x" << cols << ", got " << shape_of(m);
    errors.push_back(text.str());
    return;
  }
  cv::Mat as_double;
  m.convertTo(as_double, CV_64F);
  if (!cv::checkRange(as_double)) errors.push_back(std::string(name) + " has a non-finite value");
}

void check_distortion(std::vector<std::string>& errors, const char* name, const cv::Mat& d) {
  const int n = static_cast<int>(d.total());
  const bool vector_shape = d.rows == 1 || d.cols == 1;
  if (d.empty() || !vector_shape || (n != 4 && n != 5 && n != 8 && n != 12 && n != 14)) {
    errors.push_back(std::string(name) + " must be a vector of 4, 5, 8, 12 or 14 coefficients, got " + shape_of(d));
  }
}

void check_camera_matrix(std::vector<std::string>& errors, const char* name, const cv::Mat& k, const cv::Size& size) {
  const std::size_t before = errors.size();
  check_matrix(errors, name, k, 3, 3);
  if (errors.size() != before) return;
  cv::Mat kd;
  k.convertTo(kd, CV_64F);
  const double fx = kd.at<double>(0, 0), fy = kd.at<double>(1, 1);
  const double cx = kd.at<double>(0, 2), cy = kd.at<double>(1, 2);
  if (!(fx > 0) || !(fy > 0)) {
    std::ostringstream text;
    text << name << " focal lengths must be positive, got fx=" << fx << " fy=" << fy;
    errors.push_back(text.str());
  }
  if (size.width > 0 && (cx < 0 || cx > size.width || cy < 0 || cy > size.height)) {
    std::ostringstream text;
    text << name << " principal point must lie inside the " << size.width << "x" << size.height << " image, got (" << cx
         << ", " << cy << ")";
    errors.push_back(text.str());
  }
}

}  // namespace

double StereoCalibration::baseline_m() const {
  if (T.total() != 3) return 0.0;
  cv::Mat t;
  T.convertTo(t, CV_64F);
  return cv::norm(t);
}

std::vector<std::string> validation_errors(const StereoCalibration& c) {
  std::vector<std::string> errors;
  if (c.image_size.width <= 0 || c.image_size.height <= 0) {
    std::ostringstream text;
    text << "image_size must be positive width and height, got " << c.image_size.width << "x" << c.image_size.height;
    errors.push_back(text.str());
  }
  check_camera_matrix(errors, "K1", c.K1, c.image_size);
  check_camera_matrix(errors, "K2", c.K2, c.image_size);
  check_distortion(errors, "D1", c.D1);
  check_distortion(errors, "D2", c.D2);
  const std::size_t before_r = errors.size();
  check_matrix(errors, "R", c.R, 3, 3);
  if (errors.size() == before_r) {
    cv::Mat r;
    c.R.convertTo(r, CV_64F);
    const double orthogonality = cv::norm(r * r.t() - cv::Mat::eye(3, 3, CV_64F));
    if (orthogonality > 1e-3 || std::abs(cv::determinant(r) - 1.0) > 1e-3) {
      std::ostringstream text;
      text << "R must be a rotation matrix (orthonormal, determinant 1), |R R^T - I| = " << orthogonality;
      errors.push_back(text.str());
    }
  }
  const bool t_shape = (c.T.rows == 3 && c.T.cols == 1) || (c.T.rows == 1 && c.T.cols == 3);
  if (!t_shape) {
    errors.push_back("T must be 3x1, got " + shape_of(c.T));
  } else if (!(c.baseline_m() > 0.0) || !std::isfinite(c.baseline_m())) {
    std::ostringstream text;
    text << "T must give a baseline > 0 m, got " << c.baseline_m();
    errors.push_back(text.str());
  } else if (c.baseline_m() > 5.0) {
    std::ostringstream text;
    text << "T is in metres and its baseline must be at most 5 m, got " << c.baseline_m() << " (millimetres given?)";
    errors.push_back(text.str());
  }
  return errors;
}

StereoCalibration load_calibration(const std::filesystem::path& path) {
  const std::string where = path.string();
  if (!std::filesystem::exists(path)) throw core::InputError(where + ": calibration file not found");
  StereoCalibration c;
  try {
    cv::FileStorage fs(where, cv::FileStorage::READ | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) throw core::InputError(where + ": cannot be read as OpenCV FileStorage YAML");
    const cv::FileNode size_node = fs["image_size"];
    if (size_node.empty()) throw core::InputError(where + ": image_size is missing");
    if (size_node.isSeq() && size_node.size() == 2) {
      c.image_size = cv::Size(static_cast<int>(size_node[0]), static_cast<int>(size_node[1]));
    } else if (size_node.isMap()) {
      c.image_size = cv::Size(static_cast<int>(size_node["width"]), static_cast<int>(size_node["height"]));
    } else {
      throw core::InputError(where + ": image_size must be [width, height]");
    }
    fs["K1"] >> c.K1;
    fs["D1"] >> c.D1;
    fs["K2"] >> c.K2;
    fs["D2"] >> c.D2;
    fs["R"] >> c.R;
    fs["T"] >> c.T;
    if (!fs["rms_px"].empty()) fs["rms_px"] >> c.rms_px;
    if (!fs["epipolar_error_px"].empty()) fs["epipolar_error_px"] >> c.epipolar_error_px;
  } catch (const cv::Exception& e) {
    throw core::InputError(where + ": malformed calibration: " + e.msg);
  }
  for (cv::Mat* m : {&c.K1, &c.D1, &c.K2, &c.D2, &c.R, &c.T}) {
    if (!m->empty()) m->convertTo(*m, CV_64F);
  }
  const std::vector<std::string> errors = validation_errors(c);
  if (!errors.empty()) throw core::InputError(where + ": " + errors.front());
  return c;
}

void save_calibration(const StereoCalibration& c, const std::filesystem::path& path) {
  cv::FileStorage fs(path.string(), cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
  if (!fs.isOpened()) throw core::InputError(path.string() + ": cannot be written");
  fs << "image_size"
     << "[" << c.image_size.width << c.image_size.height << "]";
  fs << "K1" << c.K1 << "D1" << c.D1 << "K2" << c.K2 << "D2" << c.D2 << "R" << c.R << "T" << c.T;
  if (c.rms_px >= 0) fs << "rms_px" << c.rms_px;
  if (c.epipolar_error_px >= 0) fs << "epipolar_error_px" << c.epipolar_error_px;
}

}  // namespace smc::stereo
