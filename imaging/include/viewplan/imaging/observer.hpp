// The cameras of a scenario as one core::CameraObserver: the image model's cameras through
// ImageCamera, the geometric ones through core::Observe. For in-process runs (Simulate).
#pragma once

#include "viewplan/core/scenario.hpp"
#include "viewplan/core/simulation.hpp"

namespace viewplan::imaging {

/// Throws std::invalid_argument as ImageCamera and CheckMarkerIds do.
core::CameraObserver ObserverFor(const core::Scenario& scenario);

}  // namespace viewplan::imaging
