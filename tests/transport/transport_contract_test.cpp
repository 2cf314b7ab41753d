// One behavioural contract, checked on every backend: the in-memory network and the DDS
// vendor of this build (two participants in this process, talking through real DDS).
// What passes here for "inproc" and fails for DDS, or the other way, is a difference that
// service code could see.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <optional>
#include <thread>

#include <unistd.h>

#include "transport_test_support.hpp"
#include "viewplan/transport/ros_graph.hpp"
#include "viewplan/transport/transport.hpp"
#include "viewplan/wire/all_types.hpp"
#include "wire_samples.hpp"

namespace viewplan::transport {
namespace {

using namespace std::chrono_literals;
using testing::MakeSample;
using testing::TakeUntil;
using testing::ToText;
using testing::TypeLabel;
using Tick = wire::viewplan_msgs::msg::Tick;
using JointState = wire::sensor_msgs::msg::JointState;
using DiscoveryInfo = wire::rmw_dds_common::msg::ParticipantEntitiesInfo;
using HumbleDiscoveryInfo = wire::rmw_dds_common_humble::msg::ParticipantEntitiesInfo;

constexpr auto kMatchTimeout = 20s;

std::uint32_t TestDomain() { return testing::TestDomain(42); }

/// A unique topic prefix per test, so that tests sharing a domain never see each other.
std::string TopicPrefix() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string("test/") + info->test_suite_name() + "/" + info->name();
  for (char& c : name) {
    if (c == '.') c = '_';
  }
  return name + "/" + std::to_string(::getpid());
}

class TransportContract : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<Participant> MakeParticipant(const std::string& name) {
    if (GetParam() == "inproc") return CreateInProcessParticipant(network_, {TestDomain(), name});
    return CreateDdsParticipant({TestDomain(), name});
  }

  template <class T>
  void ExpectRoundTrip(Participant& sender, Participant& receiver) {
    SCOPED_TRACE(TypeLabel<T>());
    const std::string topic = TopicPrefix() + "/" + TypeLabel<T>();
    const Qos qos = QosFor(QosProfile::kLockstep);
    auto reader = receiver.CreateReader<T>(topic, qos);
    auto writer = sender.CreateWriter<T>(topic, qos);
    ASSERT_TRUE(WaitForMatched(writer, 1, kMatchTimeout));
    ASSERT_TRUE(WaitForMatched(reader, 1, kMatchTimeout));
    std::vector<T> sent;
    for (std::uint32_t seed = 1; seed <= 3; ++seed) {
      sent.push_back(MakeSample<T>(seed));
      writer.WriteAsIs(sent.back());
    }
    const std::vector<T> received = TakeUntil(reader, sent.size());
    ASSERT_EQ(received.size(), sent.size());
    for (std::size_t i = 0; i < sent.size(); ++i) {
      EXPECT_TRUE(received[i] == sent[i]) << "sample " << i << "\nsent:     " << ToText(sent[i])
                                          << "\nreceived: " << ToText(received[i]);
    }
  }

  std::shared_ptr<InProcessNetwork> network_ = CreateInProcessNetwork();
};

TEST_P(TransportContract, EveryWireTypeRoundTripsUnchanged) {
  auto sender = MakeParticipant("sender");
  auto receiver = MakeParticipant("receiver");
  // A renamed type shares its wire name with another one, which one participant cannot
  // use at once: it has its own test below.
#define VIEWPLAN_ROUND_TRIP(Type)              \
  if (!testing::IsRenamed<Type>()) {           \
    ExpectRoundTrip<Type>(*sender, *receiver); \
  }
  VIEWPLAN_WIRE_FOR_EACH_TYPE(VIEWPLAN_ROUND_TRIP)
#undef VIEWPLAN_ROUND_TRIP
}

TEST_P(TransportContract, ARenamedTypeRoundTripsAndCannotShareAParticipantWithItsNamesake) {
  static_assert(std::string_view(HumbleDiscoveryInfo::kWireTypeName) ==
                DiscoveryInfo::kDdsTypeName);
  auto sender = MakeParticipant("sender");
  auto receiver = MakeParticipant("receiver");
  ExpectRoundTrip<HumbleDiscoveryInfo>(*sender, *receiver);
  EXPECT_THROW(
      sender->CreateWriter<DiscoveryInfo>(TopicPrefix() + "/other", QosFor(QosProfile::kLatched)),
      TransportError);
}

TEST_P(TransportContract, EndpointsShareTheirParticipantsGuidPrefixAndAreReportedAsTheyComeAndGo) {
  auto participant = MakeParticipant("one");
  std::vector<EndpointEvent> events;
  participant->SetEndpointObserver([&](const EndpointEvent& event) { events.push_back(event); });
  const Guid own = participant->guid();
  std::optional<Writer<Tick>> writer(
      participant->CreateWriter<Tick>(TopicPrefix(), QosFor(QosProfile::kLockstep)));
  auto reader = participant->CreateReader<Tick>(TopicPrefix(), QosFor(QosProfile::kLockstep));
  const Guid writer_guid = writer->guid(), reader_guid = reader.guid();
  EXPECT_NE(writer_guid, reader_guid);
  for (const Guid& guid : {writer_guid, reader_guid}) {
    EXPECT_TRUE(std::equal(own.begin(), own.begin() + 12, guid.begin())) << "not the prefix";
    EXPECT_NE(guid, own);
  }
  writer.reset();
  ASSERT_EQ(events.size(), 3u);
  EXPECT_TRUE(events[0].kind == EndpointEvent::Kind::kWriter && events[0].created);
  EXPECT_EQ(events[0].guid, writer_guid);
  EXPECT_EQ(events[0].topic, TopicPrefix());
  EXPECT_TRUE(events[1].kind == EndpointEvent::Kind::kReader && events[1].created);
  EXPECT_EQ(events[1].guid, reader_guid);
  EXPECT_TRUE(events[2].kind == EndpointEvent::Kind::kWriter && !events[2].created);
  EXPECT_EQ(events[2].guid, writer_guid);
  participant->SetEndpointObserver(nullptr);
}

/// The latest ros_discovery_info sample `reader` has within a while, if any.
template <class Info>
std::optional<Info> LatestInfo(Reader<Info>& reader, std::size_t expected_writers) {
  std::optional<Info> latest;
  const auto deadline = std::chrono::steady_clock::now() + kMatchTimeout;
  while (std::chrono::steady_clock::now() < deadline) {
    while (auto sample = reader.Take()) latest = std::move(sample);
    if (latest && latest->node_entities_info_seq.size() == 1 &&
        latest->node_entities_info_seq[0].writer_gid_seq.size() == expected_writers) {
      break;
    }
    std::this_thread::sleep_for(10ms);
  }
  return latest;
}

template <class Info>
void ExpectANodeAnnouncesItsEndpoints(Participant& node_side, Participant& viewer, RosDistro distro,
                                      const std::string& topic) {
  auto reader = viewer.CreateReader<Info>("ros_discovery_info", QosFor(QosProfile::kLatched));
  std::optional<Writer<Tick>> writer;
  std::vector<Guid> endpoint_guids;
  {
    const RosGraphPresence node(node_side, {"camera_wide", "/viewplan"}, distro);
    writer.emplace(node_side.CreateWriter<Tick>(topic, QosFor(QosProfile::kLockstep)));
    auto endpoint_reader =
        node_side.CreateReader<JointState>(topic + "/j", QosFor(QosProfile::kRosDefault));
    EXPECT_EQ(node.writers(), std::vector<Guid>{writer->guid()});
    EXPECT_EQ(node.readers(), std::vector<Guid>{endpoint_reader.guid()});
    std::optional<Info> info = LatestInfo(reader, 1);
    ASSERT_TRUE(info.has_value());
    const Guid own = node_side.guid();
    EXPECT_TRUE(std::equal(own.begin(), own.end(), info->gid.data.begin()));
    ASSERT_EQ(info->node_entities_info_seq.size(), 1u);
    const auto& entry = info->node_entities_info_seq[0];
    EXPECT_EQ(entry.node_namespace, "/viewplan");
    EXPECT_EQ(entry.node_name, "camera_wide");
    ASSERT_EQ(entry.writer_gid_seq.size(), 1u);
    ASSERT_EQ(entry.reader_gid_seq.size(), 1u);
    EXPECT_EQ(entry.writer_gid_seq[0].data.size(), GidSize(distro));
    const Guid w = writer->guid(), r = endpoint_reader.guid();
    EXPECT_TRUE(std::equal(w.begin(), w.end(), entry.writer_gid_seq[0].data.begin()));
    EXPECT_TRUE(std::equal(r.begin(), r.end(), entry.reader_gid_seq[0].data.begin()));
    EXPECT_TRUE(std::all_of(entry.writer_gid_seq[0].data.begin() + 16,
                            entry.writer_gid_seq[0].data.end(), [](auto b) { return b == 0; }));
    writer.reset();  // the node says so
    info = LatestInfo(reader, 0);
    ASSERT_TRUE(info.has_value());
    EXPECT_TRUE(info->node_entities_info_seq[0].writer_gid_seq.empty());
    EXPECT_EQ(info->node_entities_info_seq[0].reader_gid_seq.size(), 1u);
  }
  // Gone with the node: endpoints made afterwards are nobody's, and nothing is reported.
  writer.emplace(node_side.CreateWriter<Tick>(topic + "/after", QosFor(QosProfile::kLockstep)));
}

TEST_P(TransportContract, ANodeAnnouncesItsEndpointsOnRosDiscoveryInfo) {
  {
    auto node_side = MakeParticipant("node");
    auto viewer = MakeParticipant("viewer");
    ExpectANodeAnnouncesItsEndpoints<DiscoveryInfo>(*node_side, *viewer, RosDistro::kJazzy,
                                                    TopicPrefix() + "/jazzy");
  }
  // The in-memory network keeps a topic's type for good (DDS forgets it with the last
  // participant that used it): Humble's layout on ros_discovery_info needs a network of its own.
  network_ = CreateInProcessNetwork();
  auto node_side = MakeParticipant("node");
  auto viewer = MakeParticipant("viewer");
  ExpectANodeAnnouncesItsEndpoints<HumbleDiscoveryInfo>(*node_side, *viewer, RosDistro::kHumble,
                                                        TopicPrefix() + "/humble");
}

TEST(RosGraph, NamesAndDistrosAreChecked) {
  EXPECT_EQ(ParseRosDistro("humble"), RosDistro::kHumble);
  EXPECT_EQ(GidSize(ParseRosDistro("humble")), 24u);
  EXPECT_EQ(GidSize(ParseRosDistro("jazzy")), 16u);
  EXPECT_STREQ(RosDistroName(ParseRosDistro("rolling")), "rolling");
  EXPECT_THROW(ParseRosDistro("foxy"), std::invalid_argument);
  EXPECT_NO_THROW(CheckRosNodeName({"planner_sl", "/viewplan"}));
  for (const char* bad : {"", "camera/wide", "2d", "a-b"}) {
    EXPECT_THROW(CheckRosNodeName({bad, "/viewplan"}), std::invalid_argument) << bad;
  }
  EXPECT_THROW(CheckRosNodeName({"world", "viewplan"}), std::invalid_argument);
}

TEST_P(TransportContract, SamplesWithDifferentSeedsDiffer) {
  // Guards the round-trip test: equal samples would hide a backend that drops fields.
  EXPECT_FALSE(MakeSample<wire::viewplan_msgs::msg::Estimate>(1) ==
               MakeSample<wire::viewplan_msgs::msg::Estimate>(2));
}

TEST_P(TransportContract, WriteStampsSequenceSourceAndSendTime) {
  auto sender = MakeParticipant("camera/wide");
  auto receiver = MakeParticipant("receiver");
  const Qos qos = QosFor(QosProfile::kLockstep);
  auto reader = receiver->CreateReader<Tick>(TopicPrefix(), qos);
  auto writer = sender->CreateWriter<Tick>(TopicPrefix(), qos);
  ASSERT_TRUE(WaitForMatched(writer, 1, kMatchTimeout));
  const auto before = detail::WallClockNow();
  Tick tick;
  EXPECT_EQ(writer.Write(tick), 1u);
  EXPECT_EQ(writer.Write(tick), 2u);
  const auto received = TakeUntil(reader, 2);
  ASSERT_EQ(received.size(), 2u);
  EXPECT_EQ(received[0].info.sequence_number, 1u);
  EXPECT_EQ(received[1].info.sequence_number, 2u);
  EXPECT_EQ(received[1].info.source, "camera/wide");
  EXPECT_GE(received[1].info.send_stamp.sec, before.sec);
}

TEST_P(TransportContract, IncompatibleQosIsReportedOnBothSidesAndNothingFlows) {
  auto sender = MakeParticipant("sender");
  auto receiver = MakeParticipant("receiver");
  // A reader that asks for reliable delivery from a best-effort writer, and one that asks
  // for transient-local history from a volatile writer: DDS request/offer forbids both.
  auto best_effort =
      sender->CreateWriter<Tick>(TopicPrefix() + "/a", QosFor(QosProfile::kSensorData));
  auto wants_reliable =
      receiver->CreateReader<Tick>(TopicPrefix() + "/a", QosFor(QosProfile::kRosDefault));
  auto volatile_writer =
      sender->CreateWriter<Tick>(TopicPrefix() + "/b", QosFor(QosProfile::kRosDefault));
  auto wants_history =
      receiver->CreateReader<Tick>(TopicPrefix() + "/b", QosFor(QosProfile::kLatched));

  const auto deadline = std::chrono::steady_clock::now() + kMatchTimeout;
  while ((best_effort.Status().incompatible_qos == 0 ||
          wants_reliable.Status().incompatible_qos == 0 ||
          volatile_writer.Status().incompatible_qos == 0 ||
          wants_history.Status().incompatible_qos == 0) &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(5ms);
  }
  EXPECT_GE(best_effort.Status().incompatible_qos, 1);
  EXPECT_GE(wants_reliable.Status().incompatible_qos, 1);
  EXPECT_GE(volatile_writer.Status().incompatible_qos, 1);
  EXPECT_GE(wants_history.Status().incompatible_qos, 1);
  EXPECT_EQ(best_effort.Status().matched, 0);
  EXPECT_EQ(wants_history.Status().matched, 0);
  Tick tick;
  best_effort.Write(tick);
  std::this_thread::sleep_for(200ms);
  EXPECT_FALSE(wants_reliable.Take().has_value());
}

TEST_P(TransportContract, CompatibleButDifferentQosMatches) {
  auto sender = MakeParticipant("sender");
  auto receiver = MakeParticipant("receiver");
  // A reliable, transient-local writer serves a best-effort, volatile reader.
  auto writer = sender->CreateWriter<Tick>(TopicPrefix(), QosFor(QosProfile::kLatched));
  auto reader = receiver->CreateReader<Tick>(TopicPrefix(), QosFor(QosProfile::kSensorData));
  EXPECT_TRUE(WaitForMatched(writer, 1, kMatchTimeout));
  EXPECT_TRUE(WaitForMatched(reader, 1, kMatchTimeout));
  EXPECT_EQ(reader.Status().incompatible_qos, 0);
}

TEST_P(TransportContract, PartitionsIsolateTopicsOfTheSameName) {
  auto sender = MakeParticipant("sender");
  auto receiver = MakeParticipant("receiver");
  auto sl_writer = sender->CreateWriter<Tick>(TopicPrefix(), QosFor(QosProfile::kLockstep, {"sl"}));
  auto ot_reader =
      receiver->CreateReader<Tick>(TopicPrefix(), QosFor(QosProfile::kLockstep, {"ot"}));
  auto sl_reader =
      receiver->CreateReader<Tick>(TopicPrefix(), QosFor(QosProfile::kLockstep, {"sl"}));
  // Both sides: a volatile sample reaches only a reader its writer has matched already.
  ASSERT_TRUE(WaitForMatched(sl_writer, 1, kMatchTimeout));
  ASSERT_TRUE(WaitForMatched(sl_reader, 1, kMatchTimeout));
  Tick tick;
  tick.instant = 7;
  sl_writer.Write(tick);
  const auto received = TakeUntil(sl_reader, 1);
  ASSERT_EQ(received.size(), 1u);
  EXPECT_EQ(received[0].instant, 7u);
  std::this_thread::sleep_for(200ms);
  EXPECT_FALSE(ot_reader.Take().has_value());
  EXPECT_EQ(ot_reader.Status().matched, 0);
  EXPECT_EQ(ot_reader.Status().incompatible_qos, 0);  // another partition is no QoS conflict
  EXPECT_EQ(sl_writer.Status().matched, 1);
}

// What a participant's writers wrote is in every matched reliable reader's history once
// WaitForAcknowledgments() returns true: a service says DONE only then (service.cpp), so
// that the STOP it brings cannot overtake a sample the network dropped and the writer has
// yet to resend. A writer moved or gone is handled; a best-effort reader is not waited for.
TEST_P(TransportContract, WhatIsAcknowledgedIsInTheReadersHistory) {
  auto sender = MakeParticipant("sender");
  auto receiver = MakeParticipant("receiver");
  Qos qos = QosFor(QosProfile::kRosDefault);
  qos.depth = 200;
  Qos best_effort = QosFor(QosProfile::kSensorData);
  auto reader = receiver->CreateReader<JointState>(TopicPrefix(), qos);
  auto unacknowledging = receiver->CreateReader<JointState>(TopicPrefix(), best_effort);
  std::optional<Writer<JointState>> writer;
  writer.emplace(sender->CreateWriter<JointState>(TopicPrefix(), qos));
  Writer<JointState> moved = std::move(*writer);
  writer.reset();
  auto gone = std::make_optional(sender->CreateWriter<JointState>(TopicPrefix() + "/gone", qos));
  gone.reset();
  ASSERT_TRUE(WaitForMatched(moved, 2, kMatchTimeout));
  ASSERT_TRUE(WaitForMatched(reader, 1, kMatchTimeout));
  for (std::uint32_t seed = 1; seed <= 150; ++seed) moved.WriteAsIs(MakeSample<JointState>(seed));
  ASSERT_TRUE(sender->WaitForAcknowledgments(10s));
  std::size_t taken = 0;
  while (reader.Take()) ++taken;  // no wait: what was acknowledged has arrived
  EXPECT_EQ(taken, 150u);
  EXPECT_TRUE(moved.WaitForAcknowledgments(0s));  // nothing new to acknowledge
}

TEST_P(TransportContract, LateTransientLocalReaderGetsTheLastSampleVolatileGetsNone) {
  auto sender = MakeParticipant("sender");
  auto writer = sender->CreateWriter<JointState>(TopicPrefix(), QosFor(QosProfile::kLatched));
  JointState first = MakeSample<JointState>(1);
  JointState last = MakeSample<JointState>(2);
  writer.WriteAsIs(first);
  writer.WriteAsIs(last);

  auto receiver = MakeParticipant("receiver");
  auto latched = receiver->CreateReader<JointState>(TopicPrefix(), QosFor(QosProfile::kLatched));
  auto late_volatile =
      receiver->CreateReader<JointState>(TopicPrefix(), QosFor(QosProfile::kRosDefault));
  const auto received = TakeUntil(latched, 1);
  ASSERT_EQ(received.size(), 1u);
  EXPECT_TRUE(received[0] == last) << ToText(received[0]);
  std::this_thread::sleep_for(200ms);
  EXPECT_FALSE(latched.Take().has_value());  // keep-last 1: the first one is gone
  EXPECT_FALSE(late_volatile.Take().has_value());
}

// A late reader of a transient-local writer gets the writer's whole history (its depth),
// not only the last sample: the services' lockstep topics rely on it when a reader
// matches after the first samples were written. (Cyclone keeps historical data by the
// durability-service QoS, whose default depth is 1; the backend sets it to the depth.)
TEST_P(TransportContract, LateTransientLocalReaderGetsTheWritersWholeHistory) {
  const Qos qos{Reliability::kReliable, Durability::kTransientLocal, 8, {}};
  auto sender = MakeParticipant("sender");
  auto writer = sender->CreateWriter<JointState>(TopicPrefix(), qos);
  std::vector<JointState> sent;
  for (std::uint32_t seed = 1; seed <= 10; ++seed) {
    sent.push_back(MakeSample<JointState>(seed));
    writer.WriteAsIs(sent.back());
  }

  auto receiver = MakeParticipant("receiver");
  auto late = receiver->CreateReader<JointState>(TopicPrefix(), qos);
  const auto received = TakeUntil(late, 8);
  ASSERT_EQ(received.size(), 8u);  // the last 8 of the 10, in order
  for (std::size_t i = 0; i < received.size(); ++i) {
    EXPECT_TRUE(received[i] == sent[i + 2]) << "sample " << i << ": " << ToText(received[i]);
  }
  std::this_thread::sleep_for(200ms);
  EXPECT_FALSE(late.Take().has_value());
}

// The lockstep profile, exactly as the services use it (topics::LockstepQos is QosFor of
// it): a reader that matches after a whole run was written still gets all of it, in order
// (the longest run, 6 instants a step, has 143 instants and the prior).
TEST_P(TransportContract, LateLockstepReaderGetsAWholeRun) {
  const Qos qos = QosFor(QosProfile::kLockstep);
  auto sender = MakeParticipant("sender");
  auto writer = sender->CreateWriter<Tick>(TopicPrefix(), qos);
  constexpr std::uint32_t kRun = 144;
  for (std::uint32_t instant = 0; instant < kRun; ++instant) {
    Tick tick;
    tick.instant = instant;
    writer.WriteAsIs(tick);
  }
  auto receiver = MakeParticipant("receiver");
  auto late = receiver->CreateReader<Tick>(TopicPrefix(), qos);
  const auto received = TakeUntil(late, kRun);
  ASSERT_EQ(received.size(), kRun);
  for (std::uint32_t i = 0; i < kRun; ++i) EXPECT_EQ(received[i].instant, i);
}

TEST_P(TransportContract, DispatchRunsHandlersOnTheCallingThreadInOrder) {
  auto sender = MakeParticipant("sender");
  auto receiver = MakeParticipant("receiver");
  std::vector<std::uint32_t> instants;
  std::thread::id handler_thread;
  auto reader = receiver->CreateReader<Tick>(TopicPrefix(), QosFor(QosProfile::kLockstep),
                                             [&](const Tick& tick) {
                                               instants.push_back(tick.instant);
                                               handler_thread = std::this_thread::get_id();
                                             });
  auto writer = sender->CreateWriter<Tick>(TopicPrefix(), QosFor(QosProfile::kLockstep));
  ASSERT_TRUE(WaitForMatched(writer, 1, kMatchTimeout));
  for (std::uint32_t instant = 0; instant < 5; ++instant) {
    Tick tick;
    tick.instant = instant;
    writer.Write(tick);
  }
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (instants.size() < 5 && std::chrono::steady_clock::now() < deadline) {
    receiver->Dispatch(100ms);
  }
  EXPECT_EQ(instants, (std::vector<std::uint32_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(handler_thread, std::this_thread::get_id());
}

TEST_P(TransportContract, DispatchTimesOutWithNothingAndWakeEndsTheWait) {
  auto receiver = MakeParticipant("receiver");
  auto reader = receiver->CreateReader<Tick>(TopicPrefix(), QosFor(QosProfile::kLockstep),
                                             [](const Tick&) {});
  EXPECT_EQ(receiver->Dispatch(50ms), 0u);

  const auto start = std::chrono::steady_clock::now();
  std::thread waker([&] {
    std::this_thread::sleep_for(100ms);
    receiver->Wake();
  });
  EXPECT_EQ(receiver->Dispatch(20s), 0u);
  waker.join();
  EXPECT_LT(std::chrono::steady_clock::now() - start, 10s);
}

TEST_P(TransportContract, AHandlerMayDestroyAnotherReaderDuringDispatch) {
  auto participant = MakeParticipant("both");
  std::optional<Reader<Tick>> second;
  int first_calls = 0;
  auto first = participant->CreateReader<Tick>(TopicPrefix(), QosFor(QosProfile::kLockstep),
                                               [&](const Tick&) {
                                                 ++first_calls;
                                                 second.reset();
                                               });
  second.emplace(
      participant->CreateReader<Tick>(TopicPrefix(), QosFor(QosProfile::kLockstep),
                                      [](const Tick&) { FAIL() << "destroyed reader called"; }));
  auto writer = participant->CreateWriter<Tick>(TopicPrefix(), QosFor(QosProfile::kLockstep));
  ASSERT_TRUE(WaitForMatched(writer, 2, kMatchTimeout));
  Tick tick;
  writer.Write(tick);
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (first_calls == 0 && std::chrono::steady_clock::now() < deadline)
    participant->Dispatch(100ms);
  EXPECT_EQ(first_calls, 1);
}

TEST_P(TransportContract, ATopicKeepsItsTypeWithinAParticipant) {
  auto participant = MakeParticipant("one");
  auto writer = participant->CreateWriter<Tick>(TopicPrefix(), QosFor(QosProfile::kLockstep));
  EXPECT_THROW(participant->CreateReader<JointState>(TopicPrefix(), QosFor(QosProfile::kLockstep)),
               TransportError);
}

INSTANTIATE_TEST_SUITE_P(Backends, TransportContract, ::testing::Values("inproc", "dds"),
                         [](const auto& backend) { return backend.param; });

TEST(DdsParticipant, AnInvalidDomainIdIsAnErrorWithTheVendorsReason) {
  try {
    CreateDdsParticipant({5000, "bad"});
    FAIL() << "domain 5000 was accepted";
  } catch (const TransportError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(std::string(DdsVendorName())), std::string::npos) << message;
    EXPECT_NE(message.find("5000"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace viewplan::transport
