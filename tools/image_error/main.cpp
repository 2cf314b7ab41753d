// viewplan_image_error: the image model's real error against the geometric model's
// assumed pixel_sigma, over many renderings of one marker at each distance and angle in the
// image (docs/model.md's table). Prints a Markdown table.
#include <CLI/CLI.hpp>
#include <Eigen/Cholesky>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "viewplan/imaging/image_camera.hpp"

namespace {

using namespace viewplan;

struct Options {
  std::string camera = "wide";
  std::vector<double> distances = {2, 4, 6, 8};
  std::vector<double> angles = {0.0, 0.5, 0.8};  // of the half aperture
  int trials = 40;
  double marker_size = core::ImageModelConfig{}.marker_size;
  std::vector<double> distortion = {0, 0, 0, 0, 0};
  std::uint64_t seed = 1;
  double decimate = core::ImageModelConfig{}.decimate;
  double min_contrast = core::ImageModelConfig{}.min_contrast;
};

struct Cell {
  int trials = 0;
  int measured = 0;
  double pixel_sq = 0.0;  // centre in the left image, squared error [px²]
  double range_sq = 0.0;  // along the ray [m²]
  double across_sq = 0.0;
  double nees = 0.0;
  double model_range = 0.0;   // the geometric model's sigma along the ray [m]
  double model_across = 0.0;  // and per axis across it
};

// One marker at `distance` and `angle` (rad, to the right) from a level camera looking +x.
core::Truth OneMarker(double distance, double angle) {
  core::Truth truth;
  truth.instant = 0;
  truth.head = core::Vector3d(0.0, 0.0, 1.5);
  truth.features.push_back(
      {7, core::FeatureKind::kLandmark,
       truth.head + distance * core::Vector3d(std::cos(angle), -std::sin(angle), 0.0)});
  return truth;
}

// `detector` finds the tag again in the left image for its centre's pixel error (the
// camera's own measurement averages the two images' rows).
Cell Measure(const imaging::ImageCamera& camera, const imaging::TagDetector& detector,
             double distance, double angle, int trials, std::mt19937_64& rng) {
  const core::Truth truth = OneMarker(distance, angle);
  const core::CameraPose X_WC = core::CameraPoseInWorld(truth.head, 0.0, 0.0, 0.0);
  const core::Vector3d p_W = truth.features[0].position;
  const core::Vector3d p_C = core::ToCamera(X_WC, p_W);
  const core::Vector3d ray = p_C.normalized();
  const Eigen::Vector4d ideal = core::ProjectStereo(camera.intrinsics(), p_C);
  const core::Matrix3d covariance_C =
      X_WC.R_WC.transpose() *
      core::TriangulationCovarianceWorld(camera.intrinsics(), p_W - X_WC.p_WC) * X_WC.R_WC;
  const auto information = covariance_C.ldlt();
  Cell cell;
  const double along_variance = ray.dot(covariance_C * ray);
  cell.model_range = std::sqrt(along_variance);
  cell.model_across = std::sqrt((covariance_C.trace() - along_variance) / 2.0);
  for (int trial = 0; trial < trials; ++trial) {
    ++cell.trials;
    const imaging::StereoFrame frame = camera.Observe(truth, {}, rng);
    if (frame.observations.size() != 1) continue;
    ++cell.measured;
    for (const imaging::TagDetection& detection : detector.Detect(frame.left)) {
      const std::vector<cv::Point2d> corners =
          imaging::Undistort(camera.lens(), {detection.corners.begin(), detection.corners.end()});
      const auto centre =
          imaging::DiagonalsCrossing({corners[0], corners[1], corners[2], corners[3]});
      if (centre)
        cell.pixel_sq += std::pow(centre->x - ideal[0], 2) + std::pow(centre->y - ideal[1], 2);
    }
    const core::Vector3d error = frame.observations[0].p_C - p_C;
    const double along = error.dot(ray);
    cell.range_sq += along * along;
    cell.across_sq += (error - along * ray).squaredNorm();
    cell.nees += error.dot(information.solve(error));
  }
  return cell;
}

void PrintRow(double distance, double angle_deg, const Cell& cell) {
  const double n = cell.measured;
  if (cell.measured == 0) {
    std::printf("| %.1f | %.1f | 0 %% | | | | | |\n", distance, angle_deg);
    return;
  }
  // The per-coordinate pixel error: the centre's squared error has two coordinates.
  std::printf("| %.1f | %.1f | %.0f %% | %.3f | %.4f / %.4f | %.5f / %.5f | %.2f |\n", distance,
              angle_deg, 100.0 * n / cell.trials, std::sqrt(cell.pixel_sq / (2 * n)),
              std::sqrt(cell.range_sq / n), cell.model_range, std::sqrt(cell.across_sq / (2 * n)),
              cell.model_across, cell.nees / n);
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{
      "The image model's error against the geometric model's pixel_sigma: one marker "
      "at each distance and angle, rendered and measured --trials times"};
  app.add_option("--camera", options.camera, "the paper's wide or tele camera")
      ->check(CLI::IsMember({"wide", "tele"}))
      ->capture_default_str();
  app.add_option("--distances", options.distances, "metres")->delimiter(',')->capture_default_str();
  app.add_option("--angles", options.angles,
                 "horizontal angle in the image, as a fraction of half the aperture")
      ->delimiter(',')
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--trials", options.trials, "renderings per cell")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--marker-size", options.marker_size, "tag edge [m]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--distortion", options.distortion, "k1,k2,p1,p2,k3")->delimiter(',')->expected(5);
  app.add_option("--seed", options.seed, "noise seed")->capture_default_str();
  app.add_option("--decimate", options.decimate, "the detector's image.decimate")
      ->check(CLI::Range(1.0, 16.0))
      ->capture_default_str();
  app.add_option("--min-contrast", options.min_contrast, "the detector's image.min_contrast")
      ->check(CLI::Range(0.0, 255.0))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  core::StereoCameraConfig config =
      options.camera == "wide" ? core::PaperWideCamera() : core::PaperTeleCamera();
  config.model = core::CameraModel::kImage;
  config.image.marker_size = options.marker_size;
  config.image.decimate = options.decimate;
  config.image.min_contrast = options.min_contrast;
  std::copy(options.distortion.begin(), options.distortion.end(), config.distortion.begin());
  const imaging::ImageCamera camera(config);
  const imaging::TagDetector detector(config.image);
  std::mt19937_64 rng(options.seed);
  std::printf(
      "%s camera (f = %.0f px, %d px images), %.2f m markers, blur %.1f px, noise %.1f, "
      "decimate %.0f, min_contrast %.0f, %d renderings per row; model sigma %.2f px\n\n",
      options.camera.c_str(), camera.intrinsics().focal_px, camera.lens().width,
      options.marker_size, config.image.blur_sigma, config.image.noise_sigma, options.decimate,
      options.min_contrast, options.trials, camera.intrinsics().pixel_sigma);
  std::printf(
      "| distance [m] | angle [deg] | measured | centre error [px] | range error: real / model [m] "
      "| across: real / model [m] | NEES (3 = model) |\n|---|---|---|---|---|---|---|\n");
  for (const double distance : options.distances) {
    for (const double fraction : options.angles) {
      const double angle = fraction * config.aperture_deg / 2.0 * 3.14159265358979323846 / 180.0;
      const Cell cell = Measure(camera, detector, distance, angle, options.trials, rng);
      PrintRow(distance, angle * 180.0 / 3.14159265358979323846, cell);
    }
  }
  return 0;
}
