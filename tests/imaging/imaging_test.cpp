// The image pipeline against the geometric model it must agree with: distortion round trip,
// render-then-detect, triangulation, and the frames where nothing is found.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>

#include "viewplan/core/scenario.hpp"
#include "viewplan/imaging/image_camera.hpp"

namespace viewplan::imaging {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

core::StereoIntrinsics Wide() { return core::MakeIntrinsics(core::PaperWideCamera()); }
core::StereoIntrinsics Tele() { return core::MakeIntrinsics(core::PaperTeleCamera()); }

// The paper's wide camera with the image model and these settings.
core::StereoCameraConfig WideImage(const std::array<double, 5>& distortion = {},
                                   double blur_sigma = 0.6, double noise_sigma = 2.0) {
  core::StereoCameraConfig config = core::PaperWideCamera();
  config.model = core::CameraModel::kImage;
  config.distortion = distortion;
  config.image.blur_sigma = blur_sigma;
  config.image.noise_sigma = noise_sigma;
  return config;
}

// A robot at the origin heading +x, head 1.5 m up, and features at the given positions.
core::Truth TruthWith(const std::vector<core::Vector3d>& positions, std::uint32_t first_id = 1) {
  core::Truth truth;
  truth.instant = 0;
  truth.head = core::Vector3d(0.0, 0.0, 1.5);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    truth.features.push_back(
        {first_id + static_cast<std::uint32_t>(i), core::FeatureKind::kLandmark, positions[i]});
  }
  return truth;
}

// The border corners of a marker (the quad libapriltag finds), projected ideally, in the
// order libapriltag gives them.
std::array<cv::Point2d, 4> ExpectedCorners(const Lens& lens, const Marker& marker,
                                           const cv::Vec3d& offset, const cv::Mat& cells,
                                           double marker_size) {
  // tagStandard41h12: 9 cells, the detected border 5 of them, 2 in from the tag's edge.
  const double cell = marker_size / (cells.rows - 2);
  const double half = 2.5 * cell;
  const cv::Vec3d c = marker.centre - offset;
  // From the tag's bottom-left, counter-clockwise as the image shows it (y down).
  const std::array<cv::Vec3d, 4> corners = {
      c - half * marker.right + half * marker.down, c + half * marker.right + half * marker.down,
      c + half * marker.right - half * marker.down, c - half * marker.right - half * marker.down};
  std::vector<cv::Point3d> points;
  for (const cv::Vec3d& p : corners) points.emplace_back(p[0], p[1], p[2]);
  const std::vector<cv::Point2d> pixels = Project(lens, points);
  return {pixels[0], pixels[1], pixels[2], pixels[3]};
}

TEST(Lens, DistortionRoundTripIsBelowOneMicroPixel) {
  // Barrel distortion of a cheap wide lens (k1 = -0.3) with tangential terms.
  const Lens lens = LensOf(Wide(), {-0.3, 0.09, 0.001, -0.0015, -0.01});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> across(-0.55, 0.55);  // inside the 60 deg aperture
  std::vector<cv::Point3d> points;
  std::vector<cv::Point2d> ideal;
  for (int i = 0; i < 500; ++i) {
    const cv::Point3d p(across(rng), across(rng), 1.0);
    points.push_back(p * (1.0 + 5.0 * (i % 7)));
    ideal.emplace_back(lens.K(0, 0) * p.x + lens.K(0, 2), lens.K(1, 1) * p.y + lens.K(1, 2));
  }
  const std::vector<cv::Point2d> distorted = Project(lens, points);
  const std::vector<cv::Point2d> back = Undistort(lens, distorted);
  double worst = 0.0, largest_shift = 0.0;
  for (std::size_t i = 0; i < ideal.size(); ++i) {
    worst = std::max(worst, cv::norm(back[i] - ideal[i]));
    largest_shift = std::max(largest_shift, cv::norm(distorted[i] - ideal[i]));
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(largest_shift, 10.0) << "the distortion should move pixels visibly";
}

TEST(Lens, ZeroDistortionIsThePinholeOfProjectStereo) {
  const core::StereoIntrinsics intrinsics = Wide();
  const Lens lens = LensOf(intrinsics, {});
  const core::Vector3d p_C(0.4, -0.3, 3.0);
  const Eigen::Vector4d expected = core::ProjectStereo(intrinsics, p_C);
  const double b = intrinsics.baseline / 2.0;
  const std::vector<cv::Point2d> left = Project(lens, {{p_C.x() + b, p_C.y(), p_C.z()}});
  EXPECT_NEAR(left[0].x, expected[0], 1e-9);
  EXPECT_NEAR(left[0].y, expected[1], 1e-9);
}

struct Detected {
  int markers = 0;
  int found = 0;
  double worst_corner = 0.0;
};

// Renders `truth` from a level, forward-looking camera and compares every detection's id
// and corners with the markers' ideal projections.
Detected RenderAndDetect(const core::StereoCameraConfig& config, const core::Truth& truth) {
  const ImageCamera camera(config);
  const core::StereoIntrinsics& intrinsics = camera.intrinsics();
  const core::CameraPose X_WC = core::CameraPoseInWorld(truth.head, 0.0, 0.0, 0.0);
  const std::vector<Marker> markers = MarkersFacing(truth, X_WC);
  std::mt19937_64 rng(11);
  const cv::Vec3d offset(-intrinsics.baseline / 2.0, 0.0, 0.0);
  const cv::Mat image = camera.renderer().Render(camera.lens(), offset, markers, rng);
  const std::vector<TagDetection> detections = TagDetector().Detect(image);
  Detected result;
  result.markers = static_cast<int>(markers.size());
  for (const Marker& marker : markers) {
    for (const TagDetection& detection : detections) {
      if (detection.id != static_cast<int>(marker.id)) continue;
      ++result.found;
      const auto expected =
          ExpectedCorners(camera.lens(), marker, offset, camera.renderer().Pattern(marker.id),
                          config.image.marker_size);
      for (int k = 0; k < 4; ++k) {
        result.worst_corner =
            std::max(result.worst_corner, cv::norm(detection.corners[k] - expected[k]));
      }
    }
  }
  EXPECT_EQ(detections.size(), static_cast<std::size_t>(result.found)) << "an id not in the scene";
  return result;
}

// Nine markers at 3 to 6 m, spread over the wide camera's image.
core::Truth NineMarkers() {
  std::vector<core::Vector3d> positions;
  for (int row = -1; row <= 1; ++row) {
    for (int col = -1; col <= 1; ++col) {
      const double range = 3.0 + (row + 1) + 0.5 * (col + 1);
      positions.emplace_back(range, 0.45 * range * col, 1.5 + 0.35 * range * row);
    }
  }
  return TruthWith(positions, 40);
}

TEST(RenderThenDetect, FindsEveryMarkerWithItsIdAndCorners) {
  const Detected result = RenderAndDetect(WideImage({}, 0.0, 0.0), NineMarkers());
  ASSERT_EQ(result.markers, 9);
  EXPECT_EQ(result.found, 9);
  // libapriltag's corners scatter by a few tenths of a pixel on these images. (A further
  // 1/8 px up and left, once ascribed to its bias, AprilRobotics/apriltag issue 334, was the
  // renderer's: tests/imaging/calibration_test.cpp.)
  EXPECT_LT(result.worst_corner, 0.6) << "px, noise-free";
}

TEST(RenderThenDetect, FindsEveryMarkerThroughBlurNoiseAndDistortion) {
  // Blur 0.6 px, noise 2 grey levels (the defaults).
  const Detected result =
      RenderAndDetect(WideImage({-0.2, 0.05, 0.0005, -0.0005, 0.0}), NineMarkers());
  EXPECT_EQ(result.found, 9);
  EXPECT_LT(result.worst_corner, 0.8) << "px";
}

TEST(Triangulation, RectifiedDisparityInvertsProjectStereo) {
  const core::StereoIntrinsics intrinsics = Tele();
  const Lens lens = LensOf(intrinsics, {});
  const core::Vector3d p_C(-0.7, 0.2, 6.5);
  const Eigen::Vector4d pixels = core::ProjectStereo(intrinsics, p_C);
  const auto point = TriangulateRectified(lens.K, intrinsics.baseline, {pixels[0], pixels[1]},
                                          {pixels[2], pixels[3]});
  ASSERT_TRUE(point);
  EXPECT_LT((*point - p_C).norm(), 1e-9);
  EXPECT_FALSE(TriangulateRectified(lens.K, intrinsics.baseline, {pixels[2], pixels[3]},
                                    {pixels[0], pixels[1]}));
}

// Over many renderings through a distorting lens, the image pipeline's triangulation
// errors normalized by the geometric model's covariance at its pixel_sigma (0.5 px): their
// mean squared Mahalanobis distance is 3 when that sigma is right, less when the pipeline
// is better than the model assumes.
TEST(Triangulation, IsNoWorseThanTheGeometricModelAssumesOnRenderedImages) {
  const ImageCamera camera(WideImage({-0.2, 0.05, 0.0005, -0.0005, 0.0}));
  const core::StereoIntrinsics& intrinsics = camera.intrinsics();
  const core::Truth truth = NineMarkers();
  const core::CameraPose X_WC = core::CameraPoseInWorld(truth.head, 0.0, 0.0, 0.0);
  std::mt19937_64 rng(3);
  double sum_nees = 0.0;
  int count = 0;
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const StereoFrame frame = camera.Observe(truth, {}, rng);
    EXPECT_EQ(frame.counts.false_ids, 0);
    for (const core::Observation& observation : frame.observations) {
      const core::Vector3d p_W = truth.features[observation.feature_id - 40].position;
      const core::Vector3d truth_C = core::ToCamera(X_WC, p_W);
      const core::Matrix3d covariance_C =
          X_WC.R_WC.transpose() * core::TriangulationCovarianceWorld(intrinsics, p_W - X_WC.p_WC) *
          X_WC.R_WC;
      const core::Vector3d error = observation.p_C - truth_C;
      sum_nees += error.dot(covariance_C.ldlt().solve(error));
      worst = std::max(worst, error.norm() / truth_C.norm());
      ++count;
    }
  }
  ASSERT_GT(count, 20 * 8);
  const double mean_nees = sum_nees / count;
  RecordProperty("mean_nees", std::to_string(mean_nees));
  std::printf(
      "image pipeline: %d measurements, mean NEES %.3f (3 = the geometric model's "
      "sigma), worst relative error %.4f\n",
      count, mean_nees, worst);
  EXPECT_LT(worst, 0.05) << "no measurement further than 5 % of its range from the truth";
  EXPECT_LT(mean_nees, 3.0) << "the image pipeline is worse than the planner assumes";
}

TEST(ImageCamera, NothingInViewGivesAnEmptyMeasurement) {
  const ImageCamera camera(WideImage());
  const core::Truth truth = NineMarkers();
  std::mt19937_64 rng(5);
  const StereoFrame frame = camera.Observe(truth, {180.0 * kDegree, 0.0}, rng);
  EXPECT_TRUE(frame.observations.empty());
  EXPECT_EQ(frame.counts.visible, 0);
  EXPECT_EQ(frame.counts.missed, 0);
}

TEST(ImageCamera, MarkersTooSmallToDecodeAreCountedAsMissed) {
  const ImageCamera camera(WideImage());
  // In the field of view, but 0.5 m markers at 60 m are 3 px wide.
  const core::Truth truth = TruthWith({{60.0, 0.0, 1.5}, {60.0, 5.0, 1.5}});
  std::mt19937_64 rng(5);
  const StereoFrame frame = camera.Observe(truth, {}, rng);
  EXPECT_TRUE(frame.observations.empty());
  EXPECT_EQ(frame.counts.visible, 2);
  EXPECT_EQ(frame.counts.missed, 2);
  EXPECT_EQ(frame.counts.occluded, 0);  // too small: neither hidden nor cut
  EXPECT_EQ(frame.counts.cut, 0);
}

TEST(ImageCamera, CountsWhyTagsInViewWereMissed) {
  const ImageCamera camera(WideImage());
  const double edge = 3.0 * std::tan(28.0 * kDegree);       // 2 deg inside the 30 deg border
  const core::Truth truth = TruthWith({{4.0, 0.0, 1.5},     // measured
                                       {8.0, 0.1, 1.5},     // behind it
                                       {3.0, edge, 1.5}});  // its card across the border
  std::mt19937_64 rng(5);
  const StereoFrame frame = camera.Observe(truth, {}, rng);
  ASSERT_EQ(frame.observations.size(), 1u);
  EXPECT_EQ(frame.observations[0].feature_id, 1u);
  EXPECT_EQ(frame.counts.visible, 3);
  EXPECT_EQ(frame.counts.missed, 2);
  EXPECT_EQ(frame.counts.occluded, 1);
  EXPECT_EQ(frame.counts.cut, 1);
}

TEST(MarkerRenderer, DrawsNothingOfTagsOutOfViewOrAtTheLens) {
  // With k1 = -0.3 the distortion polynomial folds back beyond the image: a point 60 deg
  // off the axis of the 60 deg wide camera would land near its centre. A tag 1 cm from the
  // lens would cover the image many times over. Neither may be drawn.
  const ImageCamera camera(WideImage({-0.3, 0.0, 0.0, 0.0, 0.0}, 0.0, 0.0));
  const cv::Vec3d right(1, 0, 0), down(0, 1, 0);
  const std::vector<Marker> markers = {{1, {std::tan(60.0 * kDegree) * 4.0, 0.0, 4.0}, right, down},
                                       {2, {0.0, 0.0, 0.01}, right, down}};
  std::mt19937_64 rng(1);
  const cv::Mat image = camera.renderer().Render(camera.lens(), {0, 0, 0}, markers, rng);
  double low = 0.0, high = 0.0;
  cv::minMaxLoc(image, &low, &high);
  EXPECT_EQ(low, high) << "something was drawn";
}

TEST(MarkerRenderer, AScenarioWithAnIdNoMarkerCarriesIsRefusedNamingIt) {
  std::vector<core::FeatureSpec> features(2);
  features[0].id = 3;
  features[1].id = 5000;
  features[1].kind = core::FeatureKind::kObject;
  try {
    CheckMarkerIds(features);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("object id 5000"), std::string::npos) << error.what();
  }
  features.pop_back();
  EXPECT_NO_THROW(CheckMarkerIds(features));
}

TEST(MarkerRenderer, AnIdWithoutATagIsRefusedNamingIt) {
  const MarkerRenderer renderer({});
  EXPECT_NO_THROW(renderer.Pattern(MarkerIdLimit() - 1));
  try {
    renderer.Pattern(MarkerIdLimit());
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(std::to_string(MarkerIdLimit())), std::string::npos);
  }
}

}  // namespace
}  // namespace viewplan::imaging
