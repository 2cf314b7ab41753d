// One reader per camera of a per-camera topic (commands, measurements), each handing
// its samples to one handler together with the camera they are of.
#pragma once

#include <string>

#include "viewplan/core/scenario.hpp"
#include "viewplan/transport/transport.hpp"

namespace viewplan::services {

/// Readers of `topic_of(name)` for every camera of `scenario`, by the camera's name;
/// `on_sample(camera, sample)` gets each sample.
template <class Message, class TopicOf, class Handler>
core::PerCamera<transport::Reader<Message>> CameraReaders(transport::Participant& participant,
                                                          const core::Scenario& scenario,
                                                          TopicOf topic_of,
                                                          const transport::Qos& qos,
                                                          Handler on_sample) {
  return core::PerCamera<transport::Reader<Message>>::Made(
      scenario.cameras.size(), [&](core::CameraIndex camera) {
        return participant.CreateReader<Message>(
            topic_of(core::CameraName(scenario, camera)), qos,
            [on_sample, camera](const Message& sample) { on_sample(camera, sample); });
      });
}

}  // namespace viewplan::services
