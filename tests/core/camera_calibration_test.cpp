#include "viewplan/core/camera_calibration.hpp"

#include <gtest/gtest.h>

#include <string>

namespace viewplan::core {
namespace {

// A left eye as ROS's camera_calibration writes one (its layout and digits).
constexpr const char* kLeftEye = R"(image_width: 640
image_height: 480
camera_name: narrow_stereo/left
camera_matrix:
  rows: 3
  cols: 3
  data: [430.15, 0, 306.18, 0, 430.53, 235.21, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.297, 0.0939, -0.00032, 0.0011, 0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [0.99998, -0.0058, 0.0021, 0.0058, 0.99998, -0.0015, -0.0021, 0.0015, 0.99999]
projection_matrix:
  rows: 3
  cols: 4
  data: [395.1, 0, 300.7, 0, 0, 395.1, 237.0, 0, 0, 0, 1, 0]
)";

std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// The message of the CalibrationError that parsing `text` throws.
std::string ErrorOf(const std::string& text) {
  try {
    ParseEyeCalibration(text, "left.yaml");
  } catch (const CalibrationError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(CameraCalibration, ReadsRosCameraInfoYaml) {
  const EyeCalibration eye = ParseEyeCalibration(kLeftEye, "left.yaml");
  EXPECT_EQ(eye.camera_name, "narrow_stereo/left");
  EXPECT_EQ(eye.width, 640);
  EXPECT_EQ(eye.height, 480);
  EXPECT_DOUBLE_EQ(eye.K[0], 430.15);
  EXPECT_DOUBLE_EQ(eye.K[5], 235.21);
  EXPECT_DOUBLE_EQ(eye.D[0], -0.297);
  EXPECT_DOUBLE_EQ(eye.R[1], -0.0058);
  EXPECT_DOUBLE_EQ(eye.P[2], 300.7);
}

TEST(CameraCalibration, WritesWhatItReadsBackExactly) {
  StereoIntrinsics camera{333.3333333333333, 385.3, 0.2, 0.5, 0.3};
  const StereoCalibration pair =
      StereoCalibrationOf(camera, {-0.1, 0.01, 1e-4, -2e-4, 0.0}, {"wide_left", "wide_right"});
  for (const EyeCalibration* eye : {&pair.left, &pair.right}) {
    EXPECT_EQ(ParseEyeCalibration(EyeCalibrationYaml(*eye), "written"), *eye);
  }
  EXPECT_EQ(pair.baseline, 0.2);
  EXPECT_EQ(pair.left.width, 386);
}

TEST(CameraCalibration, NamesTheKeyOfABadFile) {
  const std::string text = kLeftEye;
  const auto expect_error = [](const std::string& bad, const std::string& key) {
    const std::string message = ErrorOf(bad);
    EXPECT_NE(message.find("left.yaml"), std::string::npos) << message;
    EXPECT_NE(message.find(key), std::string::npos) << key << " not in: " << message;
  };
  expect_error(Replaced(text, "image_width: 640\n", ""), "image_width: is missing");
  expect_error(Replaced(text, "camera_matrix:", "camera_matrx:"), "camera_matrix: is missing");
  expect_error(Replaced(text, "image_height: 480\n", "image_height: 480\nfocal: 3\n"), "focal");
  expect_error(Replaced(text, "plumb_bob", "equidistant"), "distortion_model");
  expect_error(Replaced(text, "data: [430.15", "data: [-430.15"), "camera_matrix");
  expect_error(Replaced(text, ", 0, 0, 1]\ndistortion", ", 0, 1]\ndistortion"),
               "camera_matrix.data");
  expect_error(Replaced(text, "rows: 1", "rows: 2"), "distortion_coefficients.rows");
  expect_error(Replaced(text, "0.99998, -0.0058", "0.9, -0.0058"), "rectification_matrix");
  expect_error(Replaced(text, "237.0, 0, 0, 0, 1, 0]", "237.0, 0.5, 0, 0, 1, 0]"),
               "projection_matrix");
  expect_error(Replaced(text, "image_width: 640", "image_width: [640"), "not valid YAML");
}

TEST(CameraCalibration, APairSharesItsRectifiedProjection) {
  StereoIntrinsics camera{1000.0, 1000.0, 0.25, 0.5, 0.3};
  const StereoCalibration pair = StereoCalibrationOf(camera, {}, {"l", "r"});
  const std::array<std::string, 2> files{"l.yaml", "r.yaml"};
  const StereoCalibration made = MakeStereoCalibration(pair.left, pair.right, files);
  EXPECT_EQ(made.left, pair.left);
  EXPECT_EQ(made.right, pair.right);
  EXPECT_DOUBLE_EQ(made.baseline, 0.25);  // -Tx / fx'

  EyeCalibration right = pair.right;
  right.P[2] += 1.0;  // another principal point after rectification
  EXPECT_THROW(MakeStereoCalibration(pair.left, right, files), CalibrationError);
  right = pair.right;
  right.P[3] = 0.0;  // no baseline
  EXPECT_THROW(MakeStereoCalibration(pair.left, right, files), CalibrationError);
  right = pair.right;
  right.width += 1;
  try {
    MakeStereoCalibration(pair.left, right, files);
    ADD_FAILURE() << "a pair of two image sizes was taken";
  } catch (const CalibrationError& error) {
    EXPECT_NE(std::string(error.what()).find("r.yaml: image_width"), std::string::npos);
  }
}

}  // namespace
}  // namespace viewplan::core
