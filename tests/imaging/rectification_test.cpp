// Measuring through a stereo calibration (rectification.hpp, --calibration DIR): with the
// scenario's lens it is plain undistortion to the bit; with a real rig's (eyes turned, two
// lenses) it recovers points that the rig's raw images show, and ignoring R does not.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <random>

#include "viewplan/imaging/image_camera.hpp"
#include "viewplan/imaging/rectification.hpp"

namespace viewplan::imaging {
namespace {

core::StereoCameraConfig WideWithDistortion() {
  core::StereoCameraConfig config = core::PaperWideCamera();
  config.model = core::CameraModel::kImage;
  config.distortion = {-0.2, 0.05, 0.0005, -0.0005, 0.0};
  return config;
}

TEST(Rectification, WithTheScenariosLensIsUndistortionToTheBit) {
  const ImageCamera camera(WideWithDistortion());
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> pixel(0.0, camera.lens().width);
  std::vector<cv::Point2d> pixels;
  for (int i = 0; i < 200; ++i) pixels.emplace_back(pixel(rng), pixel(rng));
  const std::vector<cv::Point2d> undistorted = Undistort(camera.lens(), pixels);
  const std::vector<cv::Point2d> rectified = Rectify(camera.calibration().left, pixels);
  ASSERT_EQ(rectified.size(), undistorted.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    EXPECT_EQ(rectified[i].x, undistorted[i].x);
    EXPECT_EQ(rectified[i].y, undistorted[i].y);
  }
}

// A rig as stereoRectify leaves it: each eye turned by 1-2 degrees from the rectified
// frame, two lenses of their own, one rectified camera matrix.
core::StereoCalibration TurnedRig() {
  core::StereoCalibration rig;
  const double b = 0.12;
  const std::array<cv::Vec3d, 2> turns = {cv::Vec3d(0.01, -0.02, 0.005),
                                          cv::Vec3d(-0.015, 0.01, -0.004)};
  const std::array<std::array<double, 9>, 2> lenses = {
      std::array<double, 9>{410.0, 0.0, 322.0, 0.0, 412.0, 238.0, 0.0, 0.0, 1.0},
      std::array<double, 9>{405.0, 0.0, 317.0, 0.0, 404.0, 243.0, 0.0, 0.0, 1.0}};
  for (int e = 0; e < 2; ++e) {
    core::EyeCalibration& eye = e == 0 ? rig.left : rig.right;
    eye.width = 640;
    eye.height = 480;
    eye.K = lenses[e];
    eye.D = {e == 0 ? -0.25 : -0.22, 0.07, 0.0003, -0.0004, 0.0};
    cv::Matx33d R;
    cv::Rodrigues(turns[e], R);
    for (int i = 0; i < 9; ++i) eye.R[i] = R.val[i];
    const double tx = e == 0 ? 0.0 : -390.0 * b;
    eye.P = {390.0, 0.0, 320.0, tx, 0.0, 390.0, 240.0, 0.0, 0.0, 0.0, 1.0, 0.0};
  }
  rig.baseline = b;
  return rig;
}

// The raw pixels of p (in the rig's rectified frame, centred between the eyes) in one eye.
std::vector<cv::Point2d> RawPixels(const core::EyeCalibration& eye, double eye_x,
                                   const std::vector<cv::Point3d>& points_rig) {
  const cv::Matx33d R = RectificationOf(eye);  // raw eye axes -> rectified axes
  std::vector<cv::Point3d> in_eye;
  for (const cv::Point3d& p : points_rig) {
    const cv::Vec3d raw = R.t() * cv::Vec3d(p.x - eye_x, p.y, p.z);
    in_eye.emplace_back(raw[0], raw[1], raw[2]);
  }
  std::vector<cv::Point2d> pixels;
  cv::projectPoints(in_eye, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), CameraMatrixOf(eye), eye.D,
                    pixels);
  return pixels;
}

// Each point as a 0.1 m tag facing the rig, its four corners seen by both eyes.
std::array<std::vector<TagDetection>, 2> SyntheticDetections(
    const core::StereoCalibration& rig, const std::vector<cv::Point3d>& centres) {
  std::array<std::vector<TagDetection>, 2> detections;
  const double b = rig.baseline;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const cv::Point3d& c = centres[i];
    const std::vector<cv::Point3d> corners = {{c.x - 0.05, c.y + 0.05, c.z},
                                              {c.x + 0.05, c.y + 0.05, c.z},
                                              {c.x + 0.05, c.y - 0.05, c.z},
                                              {c.x - 0.05, c.y - 0.05, c.z}};
    for (int e = 0; e < 2; ++e) {
      const std::vector<cv::Point2d> pixels =
          RawPixels(e == 0 ? rig.left : rig.right, e == 0 ? -b / 2 : b / 2, corners);
      detections[e].push_back(
          {static_cast<int>(i) + 1, 0, 100.0, {pixels[0], pixels[1], pixels[2], pixels[3]}});
    }
  }
  return detections;
}

TEST(Rectification, TriangulatesThroughATurnedRigsCalibration) {
  const core::StereoCalibration rig = TurnedRig();
  const std::vector<cv::Point3d> centres = {
      {0.0, 0.0, 2.0}, {-0.6, 0.3, 3.5}, {0.8, -0.4, 5.0}, {0.3, 0.5, 8.0}};
  const auto [left, right] = SyntheticDetections(rig, centres);
  PairingCounts counts;
  const std::vector<core::Observation> observations =
      PairAndTriangulate(left, right, rig, 0.3, 2.0, counts);
  ASSERT_EQ(observations.size(), centres.size());
  for (const core::Observation& observation : observations) {
    const cv::Point3d& c = centres[observation.feature_id - 1];
    EXPECT_LT((observation.p_C - core::Vector3d(c.x, c.y, c.z)).norm(), 1e-6 * c.z)
        << "feature " << observation.feature_id;
  }

  // The same images measured as if the eyes were parallel (R = I): rows apart or points off.
  core::StereoCalibration parallel = rig;
  parallel.left.R = parallel.right.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  PairingCounts parallel_counts;
  const std::vector<core::Observation> wrong =
      PairAndTriangulate(left, right, parallel, 0.3, 2.0, parallel_counts);
  double worst = 0.0;
  for (const core::Observation& observation : wrong) {
    const cv::Point3d& c = centres[observation.feature_id - 1];
    worst = std::max(worst, (observation.p_C - core::Vector3d(c.x, c.y, c.z)).norm());
  }
  EXPECT_TRUE(wrong.size() < centres.size() || worst > 0.05) << "R made no difference";
}

TEST(Rectification, AnImageOfAnotherSizeThanTheCalibrationIsRefused) {
  const ImageCamera camera(WideWithDistortion(), TurnedRig());
  const cv::Mat image(385, 385, CV_8UC1, cv::Scalar(128));
  PairingCounts counts;
  EXPECT_THROW(camera.Measure(image, image, counts), std::runtime_error);
  const cv::Mat sized(480, 640, CV_8UC1, cv::Scalar(128));
  EXPECT_TRUE(camera.Measure(sized, sized, counts).empty());
}

}  // namespace
}  // namespace viewplan::imaging
