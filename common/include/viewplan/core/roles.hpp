// The paper's two cameras and two tasks: the wide camera serves self-localization (sl),
// the tele camera object tracking (ot), in S3; in S1/S2 both serve the task of the instant.
#pragma once

namespace viewplan::core {

enum class CameraRole { kWide, kTele };
enum class Task { kSelfLocalization, kObjectTracking };

}  // namespace viewplan::core
