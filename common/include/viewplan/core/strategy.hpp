// The strategies and what each one is (issue 43): one table that every place asks, instead
// of comparing against S1..S4 where it needs to know.
//
//   strategy  cameras       object filters             planning
//   S1        the two       in the joint state         coupled: one plan, the cameras rigid
//   S2        the two       in the joint state         coupled: one plan, one task an instant
//   S3        the two       one tracker of all objects per camera: sl (wide), ot (tele)
//   S4        any number    one tracker per object     assigned: a bid per task, cameras to tasks
#pragma once

#include <array>
#include <string>

#include "viewplan/core/roles.hpp"

namespace viewplan::core {

/// The paper's S1 (rigidly coupled cameras), S2 (independent cameras, one task an
/// instant) and S3 (decoupled: wide for localization, tele for the nearest object), and
/// issue 20's S4 (decoupled, one tracker per moving object, cameras assigned to tasks
/// each instant).
enum class Strategy { kS1, kS2, kS3, kS4 };

/// Where the estimator keeps the moving objects.
enum class ObjectFilters {
  kJointState,    ///< in the one filter with the robot and the landmarks (coupled)
  kOneTracker,    ///< a tracker of them all, beside the localization filter
  kOnePerObject,  ///< a tracker each, beside the localization filter
};

/// How the view directions are planned.
enum class Planning {
  kCoupled,    ///< one plan of both cameras' directions, from the joint state (a coordinator)
  kPerCamera,  ///< each camera by its own planner, from its own filter (sl and ot planners)
  kAssigned,   ///< a bid per task (sl and one per object), the cameras assigned to tasks
};

/// Which cameras' landmark measurements the localization (or coupled) filter takes.
enum class LandmarkCameras {
  kEvery,     ///< every camera's
  kWideOnly,  ///< the wide camera's; the tele gives it static objects only (DESIGN.md §7)
};

/// Which cameras' object measurements the filters that track the objects take.
enum class ObjectCameras {
  kEvery,     ///< every camera's
  kTeleOnly,  ///< the tele camera's (S3's tracker); the wide serves localization, which takes
              ///< its sightings of static objects only
};

struct StrategyTraits {
  Strategy strategy;
  const char* name;  ///< "S1" .. "S4"
  ObjectFilters object_filters;
  Planning planning;
  LandmarkCameras landmark_cameras;
  ObjectCameras object_cameras;
  /// The cameras turn as one (S1): one pan/tilt range and slew limit for both.
  bool rigid_cameras;
  /// Takes any number of cameras; the others take the paper's two (wide and tele).
  bool any_camera_count;

  /// A localization filter with the tracker(s) beside it, not one joint state.
  bool decoupled() const { return object_filters != ObjectFilters::kJointState; }
};

inline constexpr std::array<StrategyTraits, 4> kStrategies{{
    {Strategy::kS1, "S1", ObjectFilters::kJointState, Planning::kCoupled, LandmarkCameras::kEvery,
     ObjectCameras::kEvery, true, false},
    {Strategy::kS2, "S2", ObjectFilters::kJointState, Planning::kCoupled, LandmarkCameras::kEvery,
     ObjectCameras::kEvery, false, false},
    {Strategy::kS3, "S3", ObjectFilters::kOneTracker, Planning::kPerCamera,
     LandmarkCameras::kWideOnly, ObjectCameras::kTeleOnly, false, false},
    {Strategy::kS4, "S4", ObjectFilters::kOnePerObject, Planning::kAssigned,
     LandmarkCameras::kEvery, ObjectCameras::kEvery, false, true},
}};

/// Whether the localization (or coupled) filter takes `camera`'s landmark measurements.
bool TakesLandmarksOf(LandmarkCameras cameras, CameraIndex camera);
/// Whether the filters that track the objects take `camera`'s object measurements.
bool TakesObjectsOf(ObjectCameras cameras, CameraIndex camera);

/// The row of `strategy`.
const StrategyTraits& TraitsOf(Strategy strategy);
const char* StrategyName(Strategy strategy);
/// "S1" .. "S4" -> the strategy; throws std::invalid_argument otherwise.
Strategy ParseStrategy(const std::string& name);

}  // namespace viewplan::core
