// The paper's two cameras and two tasks: the wide camera serves self-localization (sl),
// the tele camera object tracking (ot), in S3; in S1/S2 both serve the task of the instant;
// in S4 each camera serves the task it is assigned each instant.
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

enum class CameraRole { kWide, kTele };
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

/// Every camera of a run, in the order a PerCamera holds them.
inline constexpr std::array<CameraRole, 2> kCameraRoles{CameraRole::kWide, CameraRole::kTele};

/// One T per camera, indexed by role: what a service keeps for each camera (its reader,
/// the commands it has seen, the last direction applied) as one value, so that code loops
/// over the cameras instead of writing the wide and the tele member out twice.
template <class T>
class PerCamera {
 public:
  /// Each camera's T default-constructed.
  PerCamera() : items_(kCameraRoles.size()) {}
  /// Each camera's T made by `make(role)`, for a T that has no default (a reader).
  template <class Make>
  static PerCamera Made(Make make) {
    std::vector<T> items;
    items.reserve(kCameraRoles.size());
    for (CameraRole role : kCameraRoles) items.push_back(make(role));
    return PerCamera(std::move(items));
  }

  T& operator[](CameraRole role) { return items_[static_cast<std::size_t>(role)]; }
  const T& operator[](CameraRole role) const { return items_[static_cast<std::size_t>(role)]; }
  /// The items in kCameraRoles' order.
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
