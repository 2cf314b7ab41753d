#include "viewplan/core/camera_calibration.hpp"

#include <cmath>

namespace viewplan::core {

StereoCalibration StereoCalibrationOf(const StereoIntrinsics& camera,
                                      const std::array<double, 5>& distortion,
                                      const std::array<std::string, 2>& names) {
  const double f = camera.focal_px;
  const double c = camera.image_size / 2.0;
  StereoCalibration pair;
  for (EyeCalibration* eye : {&pair.left, &pair.right}) {
    const bool left = eye == &pair.left;
    eye->camera_name = names[left ? 0 : 1];
    eye->width = PixelColumns(camera);
    eye->height = eye->width;
    eye->K = {f, 0.0, c, 0.0, f, c, 0.0, 0.0, 1.0};
    eye->D = distortion;
    const double tx = left ? 0.0 : -f * camera.baseline;
    eye->P = {f, 0.0, c, tx, 0.0, f, c, 0.0, 0.0, 0.0, 1.0, 0.0};
  }
  pair.baseline = camera.baseline;
  return pair;
}

std::string CalibrationFileName(const std::string& camera, bool left) {
  return camera + (left ? "-left.yaml" : "-right.yaml");
}

StereoCalibration MakeStereoCalibration(const EyeCalibration& left, const EyeCalibration& right,
                                        const std::array<std::string, 2>& sources) {
  const auto fail = [&](int eye, const std::string& why) {
    throw CalibrationError(sources[eye] + ": " + why);
  };
  if (left.width != right.width || left.height != right.height) {
    fail(1, "image_width, image_height: the right image is " + std::to_string(right.width) + "x" +
                std::to_string(right.height) + ", the left " + std::to_string(left.width) + "x" +
                std::to_string(left.height) + " (a pair has one image size)");
  }
  for (const int i : {0, 1, 2, 4, 5, 6}) {  // P's 3 x 3 part: fx', cx', fy', cy' and zeros
    if (std::abs(left.P[i] - right.P[i]) > 1e-6 * std::abs(left.P[0])) {
      fail(1,
           "projection_matrix: its 3 x 3 part differs from the left eye's (a rectified pair "
           "shares it; entry " +
               std::to_string(i) + ")");
    }
  }
  if (left.P[3] != 0.0) fail(0, "projection_matrix: the left eye's Tx must be 0");
  if (!(right.P[3] < 0.0)) {
    fail(1, "projection_matrix: the right eye's Tx = -fx' * baseline must be negative");
  }
  return {left, right, -right.P[3] / right.P[0]};
}

}  // namespace viewplan::core
