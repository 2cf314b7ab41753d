// A stereo camera's calibration as ROS keeps it: one camera_info per eye, with the raw
// image's camera matrix K and plumb_bob distortion D, the rectification R that turns the
// eye into the pair's common (rectified) orientation, and the rectified projection P, whose
// right-eye Tx = -f' b gives the baseline. It is what the image model's cameras measure with
// (`--calibration DIR`, docs/model.md) and what they publish as camera_info. The scenario's
// lens is one too (StereoCalibrationOf): a parallel pair, R = I and P = [K | Tx].
#pragma once

#include <array>
#include <stdexcept>
#include <string>

#include "viewplan/core/stereo_camera.hpp"

namespace viewplan::core {

/// A calibration file that cannot be used: the message names the file, the line and the key.
class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One eye: the fields of sensor_msgs/CameraInfo that describe the lens, row-major.
struct EyeCalibration {
  std::string camera_name;
  int width = 0;  ///< [px]
  int height = 0;
  std::array<double, 9> K{};  ///< raw camera matrix [fx 0 cx; 0 fy cy; 0 0 1]
  std::array<double, 5> D{};  ///< plumb_bob [k1, k2, p1, p2, k3]
  std::array<double, 9> R{1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< rectification (a rotation)
  std::array<double, 12> P{};  ///< rectified projection [fx' 0 cx' Tx; 0 fy' cy' 0; 0 0 1 0]
  bool operator==(const EyeCalibration&) const = default;
};

/// Both eyes of a pair whose rectified projections agree (MakeStereoCalibration checks it).
struct StereoCalibration {
  EyeCalibration left;
  EyeCalibration right;
  /// [m] The scenario's, or from the right eye's P of a file: Tx = -fx' b. (Kept, not
  /// derived from Tx each time: -(-f b) / f need not be b to the last bit.)
  double baseline = 0.0;
  bool operator==(const StereoCalibration&) const = default;
};

/// The scenario's lens as a calibration, both eyes alike: K with the principal point at the
/// image centre (as core::ProjectStereo has it), the image core::PixelColumns wide, R = I,
/// P = [K | Tx] with Tx = -f b for the right eye. `names` are the eyes' camera_name.
StereoCalibration StereoCalibrationOf(const StereoIntrinsics& camera,
                                      const std::array<double, 5>& distortion,
                                      const std::array<std::string, 2>& names);

/// "<camera>-left.yaml" or "<camera>-right.yaml": how a camera's two files are named in a
/// calibration directory (`--calibration DIR`, `viewplan_calibration_check --write DIR`).
std::string CalibrationFileName(const std::string& camera, bool left);

/// One eye's camera_info YAML, the format of ROS's camera_calibration_parsers (image_width,
/// image_height, camera_name, camera_matrix, distortion_model: plumb_bob,
/// distortion_coefficients, rectification_matrix, projection_matrix; each matrix as rows,
/// cols, data). Strict: a missing, malformed or unknown key, a non-plumb_bob model, a K or P
/// whose focal lengths are not positive or whose last row is not (0 0 1 [0]), or an R that
/// is not a rotation throws CalibrationError naming `source` and the key.
EyeCalibration ParseEyeCalibration(const std::string& yaml_text, const std::string& source);

/// The same format, written so that ParseEyeCalibration reads back the same numbers.
std::string EyeCalibrationYaml(const EyeCalibration& eye);

/// The pair, checked: both images the same size, both rectified projections the same 3 x 3
/// (to 1e-6 relative: a rectified pair shares it), the left Tx 0 and the right Tx negative
/// (the right eye to the right). Throws CalibrationError naming the eye's file and key.
StereoCalibration MakeStereoCalibration(const EyeCalibration& left, const EyeCalibration& right,
                                        const std::array<std::string, 2>& sources);

}  // namespace viewplan::core
