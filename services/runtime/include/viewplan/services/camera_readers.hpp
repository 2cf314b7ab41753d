// One reader per camera of a per-camera topic (commands, measurements), each handing
// its samples to one handler together with the camera they are of.
#pragma once

#include <string>

#include "viewplan/core/roles.hpp"
#include "viewplan/transport/transport.hpp"

namespace viewplan::services {

/// Readers of `topic_of(role)` for every camera; `on_sample(role, sample)` gets each sample.
template <class Message, class TopicOf, class Handler>
core::PerCamera<transport::Reader<Message>> CameraReaders(transport::Participant& participant,
                                                          TopicOf topic_of,
                                                          const transport::Qos& qos,
                                                          Handler on_sample) {
  return core::PerCamera<transport::Reader<Message>>::Made([&](core::CameraRole role) {
    return participant.CreateReader<Message>(
        topic_of(role), qos, [on_sample, role](const Message& sample) { on_sample(role, sample); });
  });
}

}  // namespace viewplan::services
