// The image model's cost per measurement (issue 17), by stage, against the geometric model
// on the same scene in the same invocation: render both images, find the tags in both,
// pair and triangulate, and all of it (ImageCamera::Observe). docs/benchmarks.md.
//
//   ./build/cyclonedds/bench/viewplan_image_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "viewplan/core/scenario.hpp"
#include "viewplan/core/world.hpp"
#include "viewplan/imaging/image_camera.hpp"

namespace {

using namespace viewplan;

constexpr double kDegree = 3.14159265358979323846 / 180.0;

// The paper's dynamic world at its first instant, the camera turned to landmark 3 (6, 4):
// the wide camera sees it and the object, the tele camera both near its centre.
struct Scene {
  core::Scenario scenario = core::PaperDynamicScenario();
  core::World world{scenario, 1};
  core::ViewDirection direction{27.0 * kDegree, -8.0 * kDegree};
  Scene() { world.Advance(); }
};

core::StereoCameraConfig ImageConfig(const core::Scenario& scenario, bool tele,
                                     double decimate = 1.0, double min_contrast = 40.0) {
  core::StereoCameraConfig config =
      tele ? scenario.cameras[core::kTeleCamera] : scenario.cameras[core::kWideCamera];
  config.model = core::CameraModel::kImage;
  config.image.decimate = decimate;
  config.image.min_contrast = min_contrast;
  return config;
}

void BM_Geometric(benchmark::State& state) {
  const Scene scene;
  const core::StereoIntrinsics intrinsics =
      core::MakeIntrinsics(ImageConfig(scene.scenario, state.range(0) == 1));
  std::mt19937_64 rng(1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(core::Observe(scene.world.truth(), intrinsics, scene.direction, rng));
  }
}

// state.range(0): 0 wide, 1 tele; range(1): 0 render, 1 detect, 2 pair and triangulate,
// 3 the whole Observe; range(2): the detector's decimation (image.decimate); range(3):
// its image.min_contrast (5 is libapriltag's own default, the baseline).
void BM_ImageStage(benchmark::State& state) {
  const Scene scene;
  const core::StereoCameraConfig config =
      ImageConfig(scene.scenario, state.range(0) == 1, static_cast<double>(state.range(2)),
                  static_cast<double>(state.range(3)));
  const imaging::ImageCamera camera(config);
  const imaging::TagDetector detector(config.image);
  std::mt19937_64 rng(1);
  const imaging::StereoFrame frame = camera.Observe(scene.world.truth(), scene.direction, rng);
  const auto left = detector.Detect(frame.left);
  const auto right = detector.Detect(frame.right);
  const core::CameraPose X_WC =
      core::CameraPoseInWorld(scene.world.truth().head, scene.world.truth().X_WF.theta,
                              scene.direction.pan, scene.direction.tilt);
  const std::vector<imaging::Marker> markers = imaging::MarkersFacing(scene.world.truth(), X_WC);
  const double half = camera.intrinsics().baseline / 2.0;
  for (auto _ : state) {
    switch (state.range(1)) {
      case 0:
        benchmark::DoNotOptimize(
            camera.renderer().Render(camera.lens(), {-half, 0, 0}, markers, rng));
        benchmark::DoNotOptimize(
            camera.renderer().Render(camera.lens(), {half, 0, 0}, markers, rng));
        break;
      case 1:
        benchmark::DoNotOptimize(detector.Detect(frame.left));
        benchmark::DoNotOptimize(detector.Detect(frame.right));
        break;
      case 2: {
        imaging::PairingCounts counts;
        benchmark::DoNotOptimize(imaging::PairAndTriangulate(
            left, right, camera.calibration(), camera.intrinsics().min_depth, 2.0, counts));
        break;
      }
      default:
        benchmark::DoNotOptimize(camera.Observe(scene.world.truth(), scene.direction, rng));
    }
  }
  state.counters["tags_left"] = static_cast<double>(left.size());
  state.counters["measured"] = static_cast<double>(frame.observations.size());
}

BENCHMARK(BM_Geometric)->ArgName("tele")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ImageStage)
    ->ArgNames({"tele", "stage", "decimate", "min_contrast"})
    ->ArgsProduct({{0, 1}, {0, 1, 2, 3}, {1, 2}, {5, 40}})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
