// A run's cameras and tasks. In the paper there are two cameras: the wide camera serves
// self-localization (sl), the tele camera object tracking (ot), in S3; in S1/S2 both serve
// the task of the instant. In S4 a scenario has any number of cameras, and each serves the
// task it is assigned each instant.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace viewplan::core {

/// A camera of a run, by its place in the scenario's list of cameras (Scenario::cameras).
using CameraIndex = std::size_t;
/// The paper's two cameras, which S1-S3 take: the scenario's first camera is the wide one
/// (S3 gives it to self-localization), its second the tele one (to the nearest object).
inline constexpr CameraIndex kWideCamera = 0;
inline constexpr CameraIndex kTeleCamera = 1;

enum class Task { kSelfLocalization, kObjectTracking };

/// What one camera serves in an instant: a task, and the object of an ot task (none when
/// there is no object to track).
struct CameraDuty {
  Task task = Task::kSelfLocalization;
  std::optional<std::uint32_t> object;
  bool operator==(const CameraDuty&) const = default;
};

/// "sl", "ot:<object id>", or "ot" when there was no object to track: a duty in run files.
inline std::string DutyName(const CameraDuty& duty) {
  if (duty.task == Task::kSelfLocalization) return "sl";
  return duty.object ? "ot:" + std::to_string(*duty.object) : "ot";
}

/// Cameras 0 .. count - 1: what a loop over a run's cameras walks.
inline std::vector<CameraIndex> CameraIndices(std::size_t count) {
  std::vector<CameraIndex> cameras(count);
  for (CameraIndex camera = 0; camera < count; ++camera) cameras[camera] = camera;
  return cameras;
}

/// One T per camera of a run, indexed by the camera: what a service keeps for each camera
/// (its reader, the commands it has seen, the last direction applied) as one value, so
/// that code loops over the cameras instead of writing each one's member out.
template <class T>
class PerCamera {
 public:
  /// No cameras (a value to be assigned).
  PerCamera() = default;
  /// `count` cameras, each with a default T.
  explicit PerCamera(std::size_t count) : items_(count) {}
  /// Each of `count` cameras' T made by `make(camera)`, for a T that has no default (a
  /// reader).
  template <class Make>
  static PerCamera Made(std::size_t count, Make make) {
    std::vector<T> items;
    items.reserve(count);
    for (CameraIndex camera = 0; camera < count; ++camera) items.push_back(make(camera));
    return PerCamera(std::move(items));
  }

  /// Throws std::out_of_range for a camera the run does not have.
  T& operator[](CameraIndex camera) { return items_.at(camera); }
  const T& operator[](CameraIndex camera) const { return items_.at(camera); }
  std::size_t size() const { return items_.size(); }
  /// The cameras 0 .. size() - 1.
  std::vector<CameraIndex> cameras() const { return CameraIndices(items_.size()); }
  /// The items in the cameras' order.
  auto begin() { return items_.begin(); }
  auto end() { return items_.end(); }
  auto begin() const { return items_.begin(); }
  auto end() const { return items_.end(); }
  /// Whether `holds(item)` is true of every camera's item.
  template <class Predicate>
  bool All(Predicate holds) const {
    return std::all_of(items_.begin(), items_.end(), holds);
  }

 private:
  explicit PerCamera(std::vector<T> items) : items_(std::move(items)) {}
  std::vector<T> items_;
};

}  // namespace viewplan::core
