// ROS's camera_info YAML (camera_calibration_parsers' format), read strictly and written back.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>

#include "viewplan/core/camera_calibration.hpp"
#include "yaml_map_reader.hpp"

namespace viewplan::core {

namespace {

using MapReader = YamlMapReader<CalibrationError>;

constexpr double kLargeEntry = 1e9;  // no lens has a larger matrix entry

// A {rows, cols, data} matrix of the given shape, row-major.
template <std::size_t N>
std::array<double, N> Matrix(MapReader& eye, const std::string& key, int rows, int cols,
                             const std::string& source) {
  static_assert(N > 0);
  MapReader matrix(eye.Require(key), eye.Path(key), source);
  matrix.Require("rows");
  matrix.Integer("rows", 0, rows, rows);
  matrix.Require("cols");
  matrix.Integer("cols", 0, cols, cols);
  matrix.Require("data");
  const std::vector<double> data =
      matrix.Numbers("data", N, "of " + std::to_string(N) + " numbers, row by row", kLargeEntry);
  matrix.RejectUnknownKeys();
  std::array<double, N> values{};
  for (std::size_t i = 0; i < N; ++i) values[i] = data[i];
  return values;
}

// K = [fx s cx; 0 fy cy; 0 0 1] and P = [fx' 0 cx' Tx; 0 fy' cy' 0; 0 0 1 0], fx, fy > 0.
void CheckCameraMatrix(MapReader& eye, const std::string& key, const double* m, int cols) {
  const auto at = [&](int row, int col) { return m[row * cols + col]; };
  bool ok = at(0, 0) > 0.0 && at(1, 1) > 0.0 && at(1, 0) == 0.0 && at(2, 0) == 0.0 &&
            at(2, 1) == 0.0 && at(2, 2) == 1.0;
  if (cols == 4) ok = ok && at(0, 1) == 0.0 && at(1, 3) == 0.0 && at(2, 3) == 0.0;
  if (!ok) {
    eye.Fail(eye.Path(key), eye.Child(key),
             cols == 3 ? "must be [fx s cx; 0 fy cy; 0 0 1] with fx, fy > 0"
                       : "must be [fx' 0 cx' Tx; 0 fy' cy' 0; 0 0 1 0] with fx', fy' > 0 (a "
                         "horizontal pair)");
  }
}

// R R^T = I and det R = 1, to the digits calibration tools print.
void CheckRotation(MapReader& eye, const std::array<double, 9>& r) {
  constexpr double kTolerance = 1e-4;
  bool ok = true;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double dot = 0.0;
      for (int k = 0; k < 3; ++k) dot += r[i * 3 + k] * r[j * 3 + k];
      ok = ok && std::abs(dot - (i == j ? 1.0 : 0.0)) < kTolerance;
    }
  }
  const double det = r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6]) +
                     r[2] * (r[3] * r[7] - r[4] * r[6]);
  if (!ok || !(det > 0.0)) {
    eye.Fail(eye.Path("rectification_matrix"), eye.Child("rectification_matrix"),
             "must be a rotation (R R^T = I, det R = 1, to 1e-4)");
  }
}

void ReadLens(MapReader& eye, EyeCalibration& calibration, const std::string& source) {
  calibration.K = Matrix<9>(eye, "camera_matrix", 3, 3, source);
  CheckCameraMatrix(eye, "camera_matrix", calibration.K.data(), 3);
  eye.Require("distortion_model");
  eye.Choice("distortion_model", "plumb_bob", {"plumb_bob"});
  calibration.D = Matrix<5>(eye, "distortion_coefficients", 1, 5, source);
  calibration.R = Matrix<9>(eye, "rectification_matrix", 3, 3, source);
  CheckRotation(eye, calibration.R);
  calibration.P = Matrix<12>(eye, "projection_matrix", 3, 4, source);
  CheckCameraMatrix(eye, "projection_matrix", calibration.P.data(), 4);
}

YAML::Node LoadYaml(const std::string& yaml_text, const std::string& source) {
  try {
    return YAML::Load(yaml_text);
  } catch (const YAML::Exception& error) {
    throw CalibrationError(source + ":" + std::to_string(error.mark.line + 1) +
                           ": not valid YAML: " + error.msg);
  }
}

template <std::size_t N>
void WriteMatrix(std::ostream& out, const char* key, int rows, int cols,
                 const std::array<double, N>& data) {
  out << key << ":\n  rows: " << rows << "\n  cols: " << cols << "\n  data: [";
  for (std::size_t i = 0; i < N; ++i) out << (i == 0 ? "" : ", ") << data[i];
  out << "]\n";
}

}  // namespace

EyeCalibration ParseEyeCalibration(const std::string& yaml_text, const std::string& source) {
  const YAML::Node root = LoadYaml(yaml_text, source);
  if (!root || root.IsNull()) throw CalibrationError(source + ": empty calibration file");
  MapReader eye(root, "", source);
  EyeCalibration calibration;
  eye.Require("image_width");
  calibration.width = eye.Integer("image_width", 0, 1, 100000);
  eye.Require("image_height");
  calibration.height = eye.Integer("image_height", 0, 1, 100000);
  if (eye.Has("camera_name")) {
    const YAML::Node name = eye.Child("camera_name");
    if (!name.IsScalar()) eye.Fail("camera_name", name, "must be a name");
    calibration.camera_name = name.Scalar();
  }
  ReadLens(eye, calibration, source);
  eye.RejectUnknownKeys();
  return calibration;
}

std::string EyeCalibrationYaml(const EyeCalibration& eye) {
  std::ostringstream out;
  out.precision(17);  // every double reads back as itself
  out << "image_width: " << eye.width << "\nimage_height: " << eye.height
      << "\ncamera_name: " << eye.camera_name << "\n";
  WriteMatrix(out, "camera_matrix", 3, 3, eye.K);
  out << "distortion_model: plumb_bob\n";
  WriteMatrix(out, "distortion_coefficients", 1, 5, eye.D);
  WriteMatrix(out, "rectification_matrix", 3, 3, eye.R);
  WriteMatrix(out, "projection_matrix", 3, 4, eye.P);
  return out.str();
}

}  // namespace viewplan::core
