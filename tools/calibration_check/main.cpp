// viewplan_calibration_check: estimates a camera's intrinsics and distortion back from
// rendered checkerboard views (cv::calibrateCamera) and compares them with the scenario's
// (imaging/calibration.hpp). Prints a Markdown table, each parameter's distance from the
// scenario's in the estimate's own standard deviations, and the largest pixel difference
// between the two lenses where the views saw the board.
//
//   viewplan_calibration_check --scenario FILE [--camera NAME] [--views 30] [--seed 1]
//                              [--against FILE] [--sigmas 3] [--k-coefficients 2|3]
//                              [--write DIR]
//
// --write DIR keeps the estimate as the camera's stereo calibration, both eyes with the
// estimated lens and the scenario's baseline, in ROS camera_info YAML
// (DIR/<camera>-{left,right}.yaml), which a run's cameras measure with (--calibration DIR).
//
// Exit status: 0 every parameter of the estimate is within --sigmas of --against's (default:
// the scenario's own), 1 one is not, 2 bad arguments or scenario (the message names the key).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "viewplan/core/camera_calibration.hpp"
#include "viewplan/core/scenario_yaml.hpp"
#include "viewplan/imaging/calibration.hpp"

namespace {

using namespace viewplan;

constexpr int kFailedCheck = 1;
constexpr int kUsage = 2;

struct Options {
  std::string scenario;
  std::string against;  // empty: the scenario
  std::string camera = "wide";
  std::string write_dir;  // empty: write nothing
  int views = 30;
  std::uint64_t seed = 1;
  double sigmas = 3.0;
  int k_coefficients = 2;
  imaging::Checkerboard board;
};

// The lens of `camera` in the scenario file `path`; throws core::ScenarioError naming the
// key, std::runtime_error if the file cannot be read.
struct CameraOfScenario {
  imaging::Lens lens;
  core::ImageModelConfig image;
  double baseline = 0.0;
};
CameraOfScenario LoadCamera(const std::string& path, const std::string& camera) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot read scenario " + path);
  std::stringstream text;
  text << file.rdbuf();
  const core::Scenario scenario = core::ParseScenario(text.str(), path);
  const std::optional<core::CameraIndex> index = core::CameraNamed(scenario, camera);
  if (!index) throw std::runtime_error(path + " has no camera '" + camera + "'");
  const core::StereoCameraConfig& config = scenario.cameras[*index];
  return {imaging::LensOf(core::MakeIntrinsics(config), config.distortion), config.image,
          config.baseline};
}

// Writes the estimated lens as both eyes of a parallel pair `baseline` apart: R = I, P = [K | Tx].
void WriteCalibration(const std::string& dir, const std::string& camera, const imaging::Lens& lens,
                      double baseline) {
  for (const bool left : {true, false}) {
    core::EyeCalibration eye;
    eye.camera_name = camera + (left ? "_left" : "_right");
    eye.width = lens.width;
    eye.height = lens.height;
    const cv::Matx33d& K = lens.K;
    eye.K = {K(0, 0), 0.0, K(0, 2), 0.0, K(1, 1), K(1, 2), 0.0, 0.0, 1.0};
    eye.D = lens.distortion;
    const double tx = left ? 0.0 : -K(0, 0) * baseline;
    eye.P = {K(0, 0), 0.0, K(0, 2), tx, 0.0, K(1, 1), K(1, 2), 0.0, 0.0, 0.0, 1.0, 0.0};
    const std::string path = dir + "/" + core::CalibrationFileName(camera, left);
    std::ofstream file(path);
    file << core::EyeCalibrationYaml(eye);
    if (!file.flush()) throw std::runtime_error("cannot write " + path);
    std::printf("wrote %s\n", path.c_str());
  }
}

// The nine parameters of a lens in calibrateCamera's order: fx, fy, cx, cy, k1 .. k3.
std::array<double, 9> Parameters(const imaging::Lens& lens) {
  return {lens.K(0, 0),       lens.K(1, 1),       lens.K(0, 2),
          lens.K(1, 2),       lens.distortion[0], lens.distortion[1],
          lens.distortion[2], lens.distortion[3], lens.distortion[4]};
}

// Prints the table; returns the largest distance of a parameter from the expected one, in
// the estimate's standard deviations (a parameter held fixed is not counted).
double PrintTable(const imaging::Lens& expected, const imaging::CalibrationEstimate& estimate) {
  const char* names[] = {"fx [px]", "fy [px]", "cx [px]", "cy [px]", "k1", "k2", "p1", "p2", "k3"};
  const std::array<double, 9> want = Parameters(expected);
  const std::array<double, 9> got = Parameters(estimate.lens);
  std::printf("| parameter | expected | estimated | its sigma | off by |\n|---|---|---|---|---|\n");
  double worst = 0.0;
  for (std::size_t i = 0; i < 9; ++i) {
    const double sigma = estimate.sigmas[i];
    const double off = sigma > 0.0 ? std::abs(got[i] - want[i]) / sigma : 0.0;
    worst = std::max(worst, off);
    const char* format =
        i < 4 ? "| %s | %.3f | %.3f | %.3f | %s |\n" : "| %s | %.5f | %.5f | %.5f | %s |\n";
    const std::string off_text =
        sigma > 0.0 ? std::to_string(off).substr(0, 4) + " sigma" : "fixed";
    std::printf(format, names[i], want[i], got[i], sigma, off_text.c_str());
  }
  return worst;
}

int Check(const Options& options) {
  const CameraOfScenario rendered = LoadCamera(options.scenario, options.camera);
  const CameraOfScenario expected =
      options.against.empty() ? rendered : LoadCamera(options.against, options.camera);
  std::mt19937_64 rng(options.seed);
  const imaging::CalibrationEstimate estimate = imaging::CalibrateFromRenderings(
      rendered.lens, rendered.image, options.board, options.views, rng, options.k_coefficients);
  std::printf("%s camera of %s: %d of %d checkerboard views found, RMS reprojection %.3f px\n\n",
              options.camera.c_str(), options.scenario.c_str(), estimate.views_found,
              estimate.views_tried, estimate.rms_px);
  const double worst = PrintTable(expected.lens, estimate);
  const bool within = worst <= options.sigmas;
  const char* against = options.against.empty() ? "the scenario's lens" : options.against.c_str();
  std::printf(
      "\nlargest pixel difference from %s where the views saw the board: %.3f px (over the "
      "whole image, corners extrapolated: %.3f px)\nevery parameter within %.1f sigma of %s's: "
      "%s (the farthest is %.2f sigma off)\n",
      against, imaging::LargestPixelDifference(expected.lens, estimate.lens, estimate.covered),
      imaging::LargestPixelDifference(expected.lens, estimate.lens), options.sigmas, against,
      within ? "yes" : "NO", worst);
  if (!options.write_dir.empty()) {
    WriteCalibration(options.write_dir, options.camera, estimate.lens, rendered.baseline);
  }
  return within ? 0 : kFailedCheck;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{
      "Estimates a camera's intrinsics and distortion from rendered checkerboard views "
      "(cv::calibrateCamera) and compares them with the scenario's"};
  app.add_option("--scenario", options.scenario, "scenario YAML whose camera renders the views")
      ->required();
  app.add_option("--camera", options.camera, "which camera of it (wide, tele, or one it adds)")
      ->capture_default_str();
  app.add_option("--against", options.against,
                 "compare with this scenario's camera instead (default: the same scenario)");
  app.add_option("--views", options.views, "checkerboard views rendered")
      ->check(CLI::Range(3, 1000))
      ->capture_default_str();
  app.add_option("--seed", options.seed, "poses and noise")->capture_default_str();
  app.add_option("--sigmas", options.sigmas,
                 "how many of the estimate's standard deviations a parameter may be off")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--k-coefficients", options.k_coefficients,
                 "radial terms estimated: 2 (k3 fixed at 0, as ROS's camera_calibration by "
                 "default) or 3")
      ->check(CLI::IsMember({2, 3}))
      ->capture_default_str();
  app.add_option("--write", options.write_dir,
                 "keep the estimate as the camera's stereo calibration in "
                 "DIR/<camera>-{left,right}.yaml (ROS camera_info YAML; a run's --calibration)")
      ->check(CLI::ExistingDirectory);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : kUsage;
  }
  try {
    return Check(options);
  } catch (const core::ScenarioError& error) {
    std::cerr << "viewplan_calibration_check: " << error.what() << "\n";
    return kUsage;
  } catch (const std::exception& error) {
    std::cerr << "viewplan_calibration_check: " << error.what() << "\n";
    return kUsage;
  }
}
