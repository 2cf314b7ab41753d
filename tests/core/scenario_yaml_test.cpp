#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <numbers>
#include <sstream>

#include "viewplan/core/scenario_yaml.hpp"

namespace viewplan::core {
namespace {

std::string ReadFile(const std::string& name) {
  std::ifstream file(std::string(VIEWPLAN_SCENARIO_DIR) + "/" + name);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

void ExpectSameScenario(const Scenario& loaded, const Scenario& built_in) {
  EXPECT_EQ(loaded.name, built_in.name);
  EXPECT_EQ(loaded.walk.steps, built_in.walk.steps);
  EXPECT_EQ(loaded.walk.measurements_per_step, built_in.walk.measurements_per_step);
  EXPECT_DOUBLE_EQ(loaded.walk.step_length, built_in.walk.step_length);
  EXPECT_DOUBLE_EQ(loaded.walk.start_foot.y, built_in.walk.start_foot.y);
  EXPECT_NEAR(loaded.walk.step_sigma_theta, built_in.walk.step_sigma_theta, 1e-9);
  EXPECT_DOUBLE_EQ(loaded.walk.head_height, built_in.walk.head_height);
  for (const auto& [file_camera, code_camera] :
       {std::pair{loaded.cameras[kWideCamera], built_in.cameras[kWideCamera]},
        {loaded.cameras[kTeleCamera], built_in.cameras[kTeleCamera]}}) {
    EXPECT_NEAR(MakeIntrinsics(file_camera).focal_px, MakeIntrinsics(code_camera).focal_px, 1e-9);
    EXPECT_NEAR(MakeIntrinsics(file_camera).image_size, MakeIntrinsics(code_camera).image_size,
                1e-9);
  }
  ASSERT_EQ(loaded.features.size(), built_in.features.size());
  for (std::size_t i = 0; i < loaded.features.size(); ++i) {
    EXPECT_EQ(loaded.features[i].id, built_in.features[i].id);
    EXPECT_EQ(loaded.features[i].kind, built_in.features[i].kind);
    EXPECT_TRUE(loaded.features[i].position.isApprox(built_in.features[i].position));
    EXPECT_TRUE(
        loaded.features[i].velocity_per_step.isApprox(built_in.features[i].velocity_per_step));
  }
  EXPECT_DOUBLE_EQ(loaded.filter.object_motion.random_walk_sigma,
                   built_in.filter.object_motion.random_walk_sigma);
  EXPECT_DOUBLE_EQ(loaded.filter.robot_position_sigma, built_in.filter.robot_position_sigma);
  EXPECT_EQ(loaded.grid.resolution_deg, built_in.grid.resolution_deg);
  EXPECT_EQ(loaded.task_policy, built_in.task_policy);
}

TEST(ScenarioYaml, TheScenarioFilesAreThePapersScenarios) {
  ExpectSameScenario(ParseScenario(ReadFile("paper_static.yaml"), "paper_static.yaml"),
                     PaperStaticScenario(3));
  ExpectSameScenario(ParseScenario(ReadFile("paper_dynamic.yaml"), "paper_dynamic.yaml"),
                     PaperDynamicScenario(3));
  Scenario six = PaperDynamicScenario(6);
  six.name = "paper_dynamic_6";
  ExpectSameScenario(ParseScenario(ReadFile("paper_dynamic_6.yaml"), "paper_dynamic_6.yaml"), six);
  ExpectSameScenario(ParseScenario(ReadFile("paper_multi_object.yaml"), "paper_multi_object.yaml"),
                     PaperMultiObjectScenario(3));
}

// The stronger baselines: the paper's dynamic world, another object model in its filters.
TEST(ScenarioYaml, TheBaselineFilesAreThePapersWorldWithAnotherObjectModel) {
  Scenario matched = PaperDynamicScenario(3);
  matched.name = "dynamic_matched_model";
  matched.filter.object_motion.random_walk_sigma = 0.01;
  ExpectSameScenario(
      ParseScenario(ReadFile("dynamic_matched_model.yaml"), "dynamic_matched_model.yaml"), matched);
  const Scenario velocity =
      ParseScenario(ReadFile("dynamic_constant_velocity.yaml"), "dynamic_constant_velocity.yaml");
  EXPECT_EQ(velocity.filter.object_motion.kind, ObjectMotionModel::Kind::kConstantVelocity);
  Scenario expected = PaperDynamicScenario(3);
  expected.name = "dynamic_constant_velocity";
  ExpectSameScenario(velocity, expected);
}

/// The error for `text`, or "" when it parses.
std::string ErrorFor(const std::string& text) {
  try {
    ParseScenario(text, "bad.yaml");
  } catch (const ScenarioError& error) {
    return error.what();
  }
  return "";
}

// Binary garbage with NUL bytes in it (sizeof, not strlen, gives its length).
constexpr char kGarbage[] = "\x00\x01\xff\xfe garbage";

/// A scenario text and the parts its error must name.
struct ErrorCase {
  std::string text;
  std::vector<std::string> expected;
};

void ExpectErrors(const std::vector<ErrorCase>& cases) {
  for (const ErrorCase& test : cases) {
    const std::string error = ErrorFor(test.text);
    ASSERT_FALSE(error.empty()) << "accepted: " << test.text;
    for (const std::string& part : test.expected) {
      EXPECT_NE(error.find(part), std::string::npos) << "'" << part << "' not in: " << error;
    }
  }
}

TEST(ScenarioYaml, ErrorsNameTheFileTheKeyAndTheValue) {
  const std::vector<ErrorCase> cases = {
      {"planner: {object_weighting: nearest}\n", {"planner.object_weighting", "'nearest'"}},
      {"planner: {weight_distance: 0}\n", {"planner.weight_distance", "'0'"}},
      {"planner: {camera_assignment: hungarian}\n", {"planner.camera_assignment", "'hungarian'"}},
      {"walk: {step_lenght: 0.3}\n",
       {"bad.yaml:1", "walk.step_lenght", "unknown key", "step_length"}},
      {"walk:\n  steps: many\n", {"bad.yaml:2", "walk.steps", "must be a number", "'many'"}},
      {"walk: {steps: 2.5}\n", {"walk.steps", "whole number", "'2.5'"}},
      {"walk: {step_sigma_xy: -0.1}\n", {"walk.step_sigma_xy", "must be in [0", "'-0.1'"}},
      {"walk: {step_length: .nan}\n", {"walk.step_length", "must be finite", "'.nan'"}},
      {"walk: {head_height: .inf}\n", {"walk.head_height", "must be finite"}},
      {"cameras: {wide: {aperture_deg: 0}}\n",
       {"cameras.wide.aperture_deg", "must be in (0", "'0'"}},
      {"cameras: {tele: {focal_length: 0.02, pixel_pitch: 6.0e-6, resolution_px: 640}}\n",
       {"cameras.tele", "inconsistent"}},
      {"cameras: {tele: {focal_length: 0.02}}\n",
       {"cameras.tele", "focal_length and pixel_pitch go together"}},
      {"cameras: {wide: {model: pixels}}\n",
       {"cameras.wide.model", "geometric, image", "'pixels'"}},
      {"cameras: {wide: {distortion: [-0.1, 0, 0, 0, 0]}}\n",
       {"cameras.wide.distortion", "model: image only"}},
      {"cameras: {tele: {model: image, distortion: [-0.1, 0, 0]}}\n",
       {"cameras.tele.distortion", "[k1, k2, p1, p2, k3]"}},
      {"cameras: {tele: {model: image, distortion: [-0.1, 0, 0, x, 0]}}\n",
       {"cameras.tele.distortion[3]", "must be a number", "'x'"}},
      {"cameras: {wide: {model: image, image: {marker_size: 0}}}\n",
       {"cameras.wide.image.marker_size", "must be in (0", "'0'"}},
      {"cameras: {wide: {model: image, image: {markersize: 0.4}}}\n",
       {"cameras.wide.image.markersize", "unknown key", "marker_size"}},
      {"cameras: {wide: {model: image, image: {decimate: 0.5}}}\n",
       {"cameras.wide.image.decimate", "must be in [1", "'0.5'"}},
      {"cameras: {wide: {image: {marker_size: 0.4}}}\n",
       {"cameras.wide.image", "model: image only"}},
      // Issue 20: cameras beyond the paper's two.
      {"cameras: {Rear: {resolution_px: 640}}\n", {"cameras.Rear", "lower-case letter"}},
      {"cameras: {rear-left: {resolution_px: 640}}\n", {"cameras.rear-left", "lower-case"}},
      {"cameras: {rear: {aperture_deg: 90}}\n", {"cameras.rear", "give focal_length"}},
      {"cameras: {rear: {resolution_px: 640, pan_deg: [90, 30]}}\n",
       {"cameras.rear.pan_deg", "min <= max"}},
      {"cameras: {rear: {resolution_px: 640, mount_offset: [0, 1]}}\n",
       {"cameras.rear.mount_offset", "[x, y, z]"}},
      {"cameras: {rear: {resolution_px: 640, mount: [0, 1, 0]}}\n",
       {"cameras.rear.mount", "unknown key", "mount_offset"}},
      {"cameras: {c1: {resolution_px: 64}, c2: {resolution_px: 64}, c3: {resolution_px: 64}, "
       "c4: {resolution_px: 64}, c5: {resolution_px: 64}, c6: {resolution_px: 64}, "
       "c7: {resolution_px: 64}}\n",
       {"cameras.c7", "at most 8 cameras"}},
      {"landmarks: [{id: 1, position: [1, 2]}]\n", {"landmarks[0].position", "[x, y, z]"}},
      {"landmarks: [{id: 1, position: [1, 2, 0]}, {id: 1, position: [3, 4, 0]}]\n",
       {"landmarks[1].id", "duplicates", "'1'"}},
      {"objects: [{position: [1, 2, 0]}]\n", {"objects[0].id", "is required"}},
      {"landmarks: [{id: 1, position: [0.0, 1.0, 1.5]}]\n", {"feature 1", "at the camera head"}},
      {"filter: {initial_error: random}\n", {"filter.initial_error", "zero, sampled", "'random'"}},
      {"filter: {object_model: kalman}\n",
       {"filter.object_model", "random_walk, constant_velocity", "'kalman'"}},
      {"planner: {pan_deg: [30, -30]}\n", {"planner.pan_deg", "min <= max"}},
      {"perception: {motion_classification: guess}\n",
       {"perception.motion_classification", "truth", "'guess'"}},
      {"perception: {classifier: truth}\n", {"perception.classifier", "unknown key"}},
      {"colour: red\n", {"colour", "unknown key"}},
      {"", {"bad.yaml", "empty"}},
      {"walk: [1, 2\n", {"bad.yaml", "not valid YAML"}},
      {std::string(kGarbage, sizeof kGarbage - 1), {"bad.yaml"}},
      {"- just\n- a list\n", {"the document", "must be a mapping"}},
  };
  ExpectErrors(cases);
}

TEST(ScenarioYaml, RouteErrorsNameTheLegAndTheKey) {
  ExpectErrors({
      {"walk: {route: {steps: 3}}\n", {"walk.route", "must be a list"}},
      {"walk: {route: [{turn_deg: 90}]}\n", {"walk.route[0].steps", "required"}},
      {"walk: {route: [{steps: 0, turn_deg: 90}]}\n", {"walk.route[0].steps", "'0'"}},
      {"walk: {route: [{steps: 4, turn_deg: 270}]}\n", {"walk.route[0].turn_deg", "'270'"}},
      {"walk: {route: [{steps: 4, turn: 90}]}\n", {"walk.route[0].turn", "unknown key"}},
  });
}

TEST(ScenarioYaml, LeftOutKeysTakeTheDocumentedDefaults) {
  const Scenario minimal =
      ParseScenario("name: tiny\nlandmarks: [{id: 7, position: [1, 2, 0.5]}]\n", "tiny.yaml");
  const Scenario defaults;
  EXPECT_EQ(minimal.walk.steps, defaults.walk.steps);
  EXPECT_DOUBLE_EQ(minimal.walk.step_sigma_theta, defaults.walk.step_sigma_theta);
  EXPECT_NEAR(MakeIntrinsics(minimal.cameras[kWideCamera]).focal_px,
              MakeIntrinsics(PaperWideCamera()).focal_px, 1e-9);
  ASSERT_EQ(minimal.features.size(), 1u);
  EXPECT_EQ(minimal.features[0].velocity_per_step, Vector3d::Zero());
  EXPECT_FALSE(minimal.grid.max_slew_deg.has_value());
  EXPECT_EQ(minimal.cameras[kWideCamera].model, CameraModel::kGeometric);
  EXPECT_EQ(minimal.cameras[kTeleCamera].model, CameraModel::kGeometric);
  EXPECT_FALSE(minimal.cameras[kWideCamera].max_range.has_value());  // every distance
}

TEST(ScenarioYaml, AWalkTakesItsRoute) {
  const Scenario loop = ParseScenario(
      "walk: {route: [{steps: 134, turn_deg: 90}, {steps: 75, turn_deg: -45}, {steps: 2}]}\n"
      "landmarks: [{id: 7, position: [1, 2, 0.5]}]\n",
      "loop.yaml");
  ASSERT_EQ(loop.walk.route.size(), 3U);
  EXPECT_EQ(loop.walk.route[1].steps, 75);
  EXPECT_NEAR(loop.walk.route[1].turn, -std::numbers::pi / 4.0, 1e-15);
  EXPECT_EQ(loop.walk.route[2].turn, 0.0);
  EXPECT_TRUE(ParseScenario("name: straight\n", "straight.yaml").walk.route.empty());
}

TEST(ScenarioYaml, ACameraTakesItsRange) {
  const Scenario ranged = ParseScenario(
      "name: ranged\ncameras: {wide: {max_range: 4.9}, tele: {max_range: 15.4}}\n"
      "landmarks: [{id: 7, position: [1, 2, 0.5]}]\n",
      "ranged.yaml");
  EXPECT_EQ(ranged.cameras[kWideCamera].max_range, 4.9);
  EXPECT_EQ(MakeIntrinsics(ranged.cameras[kTeleCamera]).max_range, 15.4);
  for (const char* bad : {"-1", "0", "far", ".inf", "[1, 2]"}) {
    try {
      ParseScenario(std::string("name: bad\ncameras: {tele: {max_range: ") + bad +
                        "}}\nlandmarks: [{id: 7, position: [1, 2, 0.5]}]\n",
                    "bad.yaml");
      FAIL() << "accepted max_range " << bad;
    } catch (const ScenarioError& error) {
      EXPECT_NE(std::string(error.what()).find("cameras.tele.max_range"), std::string::npos)
          << error.what();
    }
  }
}

TEST(ScenarioYaml, S4sSettingsAreThePlanners) {
  const Scenario defaults = ParseScenario("name: s4\n", "s4.yaml");
  EXPECT_EQ(defaults.assignment.object_weighting, ObjectWeighting::kEqual);
  EXPECT_EQ(defaults.assignment.rule, AssignmentRule::kBestGain);
  EXPECT_EQ(defaults.assignment.hysteresis, AssignmentConfig{}.hysteresis);
  const Scenario set = ParseScenario(
      "planner: {object_weighting: inverse_distance, weight_distance: 2.5, "
      "assignment_hysteresis: 0.3, camera_assignment: s3_wiring}\n",
      "s4.yaml");
  EXPECT_EQ(set.assignment.object_weighting, ObjectWeighting::kInverseDistance);
  EXPECT_EQ(set.assignment.weight_distance, 2.5);
  EXPECT_EQ(set.assignment.hysteresis, 0.3);
  EXPECT_EQ(set.assignment.rule, AssignmentRule::kS3Wiring);
  // S4's scene: four people walking, the paper's walk and cameras.
  const Scenario plaza = ParseScenario(ReadFile("plaza_4_people.yaml"), "plaza_4_people.yaml");
  EXPECT_EQ(std::count_if(plaza.features.begin(), plaza.features.end(),
                          [](const FeatureSpec& f) {
                            return f.kind == FeatureKind::kObject && !ClassifiedStatic(f);
                          }),
            4);
  EXPECT_EQ(plaza.walk.steps, PaperDynamicScenario().walk.steps);
}

// Issue 20: the paper's two cameras come first, as the file changes them; every other
// name adds a camera, in the file's order, with its own mount and limits.
TEST(ScenarioYaml, CamerasBeyondThePapersTwoComeInTheFilesOrder) {
  const Scenario scenario = ParseScenario(
      "cameras:\n"
      "  rear: {aperture_deg: 90, resolution_px: 640, mount_offset: [-0.1, 0.0, 0.05],\n"
      "         pan_deg: [-30, 170], tilt_deg: [-45, 10], max_slew_deg: 20}\n"
      "  tele: {pixel_sigma: 0.8}\n"
      "  side_2: {resolution_px: 320}\n"
      "planner: {pan_deg: [-120, 120]}\n",
      "cameras.yaml");
  ASSERT_EQ(scenario.cameras.size(), 4u);
  EXPECT_EQ(CameraName(scenario, kWideCamera), "wide");
  EXPECT_EQ(CameraName(scenario, kTeleCamera), "tele");
  EXPECT_EQ(CameraName(scenario, 2), "rear");
  EXPECT_EQ(CameraName(scenario, 3), "side_2");
  EXPECT_EQ(CameraNamed(scenario, "side_2"), CameraIndex{3});
  EXPECT_EQ(CameraNamed(scenario, "front"), std::nullopt);
  EXPECT_EQ(scenario.cameras[kTeleCamera].pixel_sigma, 0.8);
  EXPECT_EQ(scenario.cameras[kTeleCamera].focal_length, PaperTeleCamera().focal_length);
  EXPECT_EQ(scenario.cameras[2].mount_offset, Vector3d(-0.1, 0.0, 0.05));
  EXPECT_EQ(MakeIntrinsics(scenario.cameras[2]).mount_offset, Vector3d(-0.1, 0.0, 0.05));
  EXPECT_EQ(scenario.cameras[3].mount_offset, Vector3d::Zero());
  // Each camera's directions: its own limits, the planner's where it gives none.
  const ViewGrid rear = CameraGrid(scenario, 2);
  EXPECT_EQ(rear.pan_min_deg, -30.0);
  EXPECT_EQ(rear.pan_max_deg, 170.0);
  EXPECT_EQ(rear.tilt_min_deg, -45.0);
  EXPECT_EQ(rear.tilt_max_deg, 10.0);
  EXPECT_EQ(rear.max_slew_deg, 20.0);
  EXPECT_EQ(rear.resolution_deg, scenario.grid.resolution_deg);
  const ViewGrid side = CameraGrid(scenario, 3);
  EXPECT_EQ(side.pan_min_deg, -120.0);
  EXPECT_EQ(side.tilt_max_deg, scenario.grid.tilt_max_deg);
  EXPECT_FALSE(side.max_slew_deg.has_value());
  // S1-S3 take the paper's two cameras; S4 takes more, but no slew limit.
  EXPECT_NE(StrategyRefusal(scenario, Strategy::kS3).value_or("").find("has 4: only S4 takes more"),
            std::string::npos);
  EXPECT_NE(StrategyRefusal(scenario, Strategy::kS4).value_or("").find("cameras.rear.max_slew_deg"),
            std::string::npos);
  // S1's coupled cameras take one range: a tele camera with its own is refused.
  const Scenario uneven = ParseScenario("cameras: {tele: {tilt_deg: [-30, 30]}}\n", "s1.yaml");
  EXPECT_NE(StrategyRefusal(uneven, Strategy::kS1).value_or("").find("S1 couples"),
            std::string::npos);
  EXPECT_EQ(StrategyRefusal(uneven, Strategy::kS2), std::nullopt);
  // The three-camera scene: the plaza's people, and a third camera on the right shoulder.
  const Scenario plaza = ParseScenario(ReadFile("plaza_3_cameras.yaml"), "plaza_3_cameras.yaml");
  ASSERT_EQ(plaza.cameras.size(), 3u);
  EXPECT_EQ(StrategyRefusal(plaza, Strategy::kS4), std::nullopt);
  EXPECT_EQ(MovingObjects(plaza).size(), 4u);
}

TEST(ScenarioYaml, TheImageModelTakesItsDistortionAndSettings) {
  const Scenario scenario = ParseScenario(
      "cameras:\n"
      "  tele:\n"
      "    model: image\n"
      "    distortion: [-0.25, 0.07, 0.001, -0.002, 0.01]\n"
      "    image: {marker_size: 0.3, blur_sigma: 0, noise_sigma: 4, background: 90,\n"
      "            max_row_difference: 1.5, decimate: 2, min_contrast: 25}\n"
      "landmarks: [{id: 7, position: [1, 2, 0.5]}]\n",
      "image.yaml");
  EXPECT_EQ(scenario.cameras[kWideCamera].model, CameraModel::kGeometric);
  EXPECT_EQ(scenario.cameras[kTeleCamera].model, CameraModel::kImage);
  EXPECT_EQ(scenario.cameras[kTeleCamera].distortion,
            (std::array<double, 5>{-0.25, 0.07, 0.001, -0.002, 0.01}));
  EXPECT_DOUBLE_EQ(scenario.cameras[kTeleCamera].image.marker_size, 0.3);
  EXPECT_DOUBLE_EQ(scenario.cameras[kTeleCamera].image.blur_sigma, 0.0);
  EXPECT_DOUBLE_EQ(scenario.cameras[kTeleCamera].image.noise_sigma, 4.0);
  EXPECT_DOUBLE_EQ(scenario.cameras[kTeleCamera].image.background, 90.0);
  EXPECT_DOUBLE_EQ(scenario.cameras[kTeleCamera].image.max_row_difference, 1.5);
  EXPECT_DOUBLE_EQ(scenario.cameras[kTeleCamera].image.decimate, 2.0);
  EXPECT_DOUBLE_EQ(scenario.cameras[kTeleCamera].image.min_contrast, 25.0);
  EXPECT_DOUBLE_EQ(scenario.cameras[kWideCamera].image.marker_size, ImageModelConfig{}.marker_size);
}

// ---- the format's one field list (scenario_fields.hpp): writer, setter, key table

// Every file of scenarios/, and a scenario with every optional part given (an added camera
// of the image model, limits, a route, objects), written out and read back: the same.
TEST(ScenarioYaml, WrittenOutEveryScenarioReadsBackEqual) {
  for (const char* name :
       {"paper_static.yaml", "paper_dynamic.yaml", "paper_dynamic_6.yaml",
        "paper_multi_object.yaml", "dynamic_matched_model.yaml", "dynamic_constant_velocity.yaml",
        "corridor_256.yaml", "floor_1000.yaml", "plaza_4_people.yaml", "plaza_3_cameras.yaml"}) {
    const Scenario scenario = ParseScenario(ReadFile(name), name);
    const std::string written = ScenarioYaml(scenario);
    EXPECT_TRUE(ParseScenario(written, "written") == scenario) << name << ":\n" << written;
  }
  const Scenario every_part = ParseScenario(
      "name: 'every part: 1'\n"
      "walk: {step_sigma_theta_deg: 0.7, route: [{steps: 3, turn_deg: 33.3}, {steps: 2}],\n"
      "       follow_route: true, start_foot: [0.1, 0.2, 0.3], start_side: left}\n"
      "cameras:\n"
      "  tele: {max_range: 12.5, pan_deg: [-20, 40.5], max_slew_deg: 7}\n"
      "  side: {resolution_px: 320, aperture_deg: 45, model: image,\n"
      "         distortion: [0.1, 0, 0, 0, 0], image: {plan_whole_tags: false},\n"
      "         mount_offset: [0, -0.25, -0.15]}\n"
      "landmarks: [{id: 3, position: [1, 2, 0.5]}]\n"
      "objects: [{id: 9, position: [2, 3, 1], velocity_per_step: [0.01, 0, 0]}]\n"
      "filter: {robot_heading_sigma_deg: 1.1, object_model: constant_velocity}\n"
      "planner: {max_slew_deg: 20, camera_assignment: s3_wiring}\n",
      "every_part.yaml");
  EXPECT_TRUE(ParseScenario(ScenarioYaml(every_part), "written") == every_part)
      << ScenarioYaml(every_part);
  // A file's degrees whose radians, times 180 / pi, are another number of degrees
  // (2.2100000000000004), whose radians are not the file's.
  const double turn =
      ParseScenario("walk: {route: [{steps: 1, turn_deg: 2.21}]}\n", "turn").walk.route[0].turn;
  Scenario turned = every_part;
  turned.walk.route[0].turn = turn;
  EXPECT_EQ(ParseScenario(ScenarioYaml(turned), "written").walk.route[0].turn, turn);
}

TEST(ScenarioYaml, ASetValueChangesThatFieldOnly) {
  Scenario scenario = ParseScenario(ReadFile("plaza_3_cameras.yaml"), "plaza");
  Scenario expected = scenario;
  SetScenarioValue(scenario, "cameras.tele.max_range", "9.5", "plaza --set");
  expected.cameras[kTeleCamera].max_range = 9.5;
  EXPECT_TRUE(scenario == expected);
  // A camera the scenario has is changed, not added again; a new name adds one.
  const std::size_t cameras = scenario.cameras.size();
  SetScenarioValue(scenario, "cameras." + scenario.cameras.back().name + ".baseline", "0.3", "s");
  EXPECT_EQ(scenario.cameras.size(), cameras);
  EXPECT_EQ(scenario.cameras.back().baseline, 0.3);
  SetScenarioValue(scenario, "cameras.rear.resolution_px", "640", "s");
  ASSERT_EQ(scenario.cameras.size(), cameras + 1);
  EXPECT_EQ(scenario.cameras.back().name, "rear");
  // A list is replaced whole; the objects stay after the landmarks.
  SetScenarioValue(scenario, "landmarks", "[{id: 900, position: [5, 5, 1]}]", "s");
  EXPECT_EQ(scenario.features.front().id, 900u);
  EXPECT_EQ(std::count_if(scenario.features.begin(), scenario.features.end(),
                          [](const FeatureSpec& f) { return f.kind == FeatureKind::kLandmark; }),
            1);
  EXPECT_EQ(scenario.features.back().kind, FeatureKind::kObject);
  EXPECT_THROW(SetScenarioValue(scenario, "objects", "[{id: 900, position: [6, 5, 1]}]", "s"),
               ScenarioError);  // the landmark's id
}

TEST(ScenarioYaml, ASetValueIsCheckedAsAFileValueIs) {
  Scenario scenario;
  const auto error_of = [&scenario](const std::string& key, const std::string& value) {
    try {
      SetScenarioValue(scenario, key, value, "base.yaml with " + key + "=" + value);
    } catch (const ScenarioError& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of("filter.landmark_sigma", "-1"),
            "base.yaml with filter.landmark_sigma=-1: filter.landmark_sigma: must be in [0, 100] "
            "(got '-1')");
  EXPECT_EQ(error_of("walk.steps.count", "3"),
            "base.yaml with walk.steps.count=3: walk.steps is "
            "not a mapping");
  EXPECT_EQ(error_of("cameras.tele.pan_deg.low", "3"),
            "base.yaml with cameras.tele.pan_deg.low=3: cameras.tele.pan_deg is not a mapping");
  EXPECT_NE(error_of("planner.nope", "3").find("planner.nope: unknown key"), std::string::npos);
  EXPECT_NE(error_of("cameras.wide.distortion", "[0, 0, 0, 0, 0]").find("applies to model: image"),
            std::string::npos);
  EXPECT_TRUE(scenario == Scenario{});  // every refused value left it as it was
}

// A name goes into results, file names and JSON, and must come back from a written file.
TEST(ScenarioYaml, ANameIsPrintableUtf8) {
  EXPECT_EQ(ParseScenario("name: Flur_3 \u00fcber\n", "n").name, "Flur_3 \u00fcber");
  for (const std::string bad : {"name: \"a\\x18b\"\n",
                                "name: a\xff"
                                "b\n",
                                "name: a\xc0\x80\n"}) {
    EXPECT_THROW(ParseScenario(bad, "n"), ScenarioError) << bad;
  }
}

// scenarios/README.md's table of keys is the field list's (ScenarioKeysMarkdown).
TEST(ScenarioYaml, TheReadmeListsEveryKeyWithItsDefault) {
  const std::string readme = ReadFile("README.md");
  const std::string mark = "<!-- scenario-keys -->\n";
  const auto begin = readme.find(mark);
  ASSERT_NE(begin, std::string::npos) << "scenarios/README.md has no " << mark;
  const auto end = readme.find(mark, begin + mark.size());
  ASSERT_NE(end, std::string::npos) << "scenarios/README.md has one " << mark;
  EXPECT_EQ(readme.substr(begin + mark.size(), end - begin - mark.size()), ScenarioKeysMarkdown())
      << "scenarios/README.md's table is not the field list's (common/src/scenario_fields.hpp): "
         "put `viewplan scenario keys`'s output between its marks";
}

}  // namespace
}  // namespace viewplan::core
