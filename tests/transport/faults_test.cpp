// The fault decorator (transport/faults.hpp) on the in-memory network: the spec's grammar,
// and that delay, reordering, duplication and loss happen at the rates asked, are seeded,
// and lose nothing that was not dropped.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <set>
#include <vector>

#include "viewplan/transport/faults.hpp"
#include "viewplan/transport/transport.hpp"
#include "viewplan/wire/all_types.hpp"

namespace viewplan::transport {
namespace {

using namespace std::chrono_literals;
using Tick = wire::viewplan_msgs::msg::Tick;

TEST(FaultSpec, ReadsEveryPartAndWritesItBack) {
  const FaultSpec spec =
      ParseFaultSpec("delay=0.5..20ms,reorder=0.1,duplicate=0.05,drop=0.01,seed=7,topics=/tick");
  EXPECT_EQ(spec.min_delay, 500us);
  EXPECT_EQ(spec.max_delay, 20ms);
  EXPECT_DOUBLE_EQ(spec.reorder, 0.1);
  EXPECT_DOUBLE_EQ(spec.duplicate, 0.05);
  EXPECT_DOUBLE_EQ(spec.drop, 0.01);
  EXPECT_EQ(spec.seed, 7U);
  EXPECT_EQ(spec.topics, "/tick");
  EXPECT_EQ(ParseFaultSpec(Describe(spec)), spec);
  EXPECT_EQ(ParseFaultSpec("delay=3").max_delay, 3ms);
  EXPECT_EQ(ParseFaultSpec("delay=3").min_delay, 3ms);
  EXPECT_TRUE(ParseFaultSpec("").none());
  EXPECT_TRUE(ParseFaultSpec("none").none());
  EXPECT_TRUE(ParseFaultSpec("seed=4").none());
  EXPECT_EQ(Describe(FaultSpec{}), "none");
}

TEST(FaultSpec, RefusesWhatItCannotRead) {
  for (const char* bad :
       {"delay=5..2", "delay=-1", "delay=x", "reorder=1.5", "drop=-0.1", "duplicate=", "seed=-3",
        "jitter=3", "topics=", "reorder", "delay=1,,drop=0.1"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(ParseFaultSpec(bad), std::invalid_argument);
  }
  try {
    ParseFaultSpec("delay=1,reorder=2");
    FAIL() << "reorder=2 was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()), "fault spec: 'reorder=2': want a probability, 0-1");
  }
}

/// Writes `count` ticks (instant 0, 1, ...) from a plain participant to one behind `spec`
/// and returns the instants in the order its reader delivered them. The reader takes them
/// 200 at a time, so that which faults they meet does not depend on this host's timing.
std::vector<std::uint32_t> Deliveries(const FaultSpec& spec, std::uint32_t count,
                                      FaultCounts* counts = nullptr) {
  auto network = CreateInProcessNetwork();
  auto sender = CreateInProcessParticipant(network, {1, "sender"});
  auto receiver = WithFaults(CreateInProcessParticipant(network, {1, "receiver"}), spec);
  std::vector<std::uint32_t> delivered;
  const Qos qos = QosFor(QosProfile::kLockstep);  // keeps 256 samples: more than a batch
  auto reader = receiver->CreateReader<Tick>(
      "ticks", qos, [&](const Tick& tick) { delivered.push_back(tick.instant); });
  auto writer = sender->CreateWriter<Tick>("ticks", qos);
  for (std::uint32_t instant = 0; instant < count; ++instant) {
    Tick tick;
    tick.instant = instant;
    writer.Write(tick);
    if (instant % 200 == 199) receiver->Dispatch(0ms);
  }
  // Until nothing is left held: the longest delay and hold, and some scheduling slack.
  const auto until = std::chrono::steady_clock::now() + spec.max_delay + kLongestHold + 200ms;
  while (std::chrono::steady_clock::now() < until) receiver->Dispatch(10ms);
  if (counts) *counts = receiver->counts();
  return delivered;
}

TEST(FaultInjectingParticipant, WithoutFaultsDeliversEverythingInOrder) {
  FaultCounts counts;
  const auto delivered = Deliveries(FaultSpec{}, 200, &counts);
  ASSERT_EQ(delivered.size(), 200U);
  EXPECT_TRUE(std::is_sorted(delivered.begin(), delivered.end()));
  EXPECT_EQ(counts.samples, 200U);
  EXPECT_EQ(counts.delayed + counts.reordered + counts.duplicated + counts.dropped, 0U);
}

TEST(FaultInjectingParticipant, ReordersDuplicatesAndDropsAtTheRatesAsked) {
  const FaultSpec spec = ParseFaultSpec("reorder=0.2,duplicate=0.1,drop=0.05,seed=3");
  FaultCounts counts;
  const std::uint32_t sent = 2000;
  const auto delivered = Deliveries(spec, sent, &counts);
  EXPECT_EQ(counts.samples, sent);
  // Binomial counts: each bound is about five standard deviations wide.
  EXPECT_NEAR(static_cast<double>(counts.dropped), 0.05 * sent, 50.0);
  EXPECT_NEAR(static_cast<double>(counts.duplicated), 0.1 * 0.95 * sent, 70.0);
  EXPECT_GT(counts.reordered, 150U);  // one in five, but never while one is already held
  EXPECT_EQ(delivered.size(), sent - counts.dropped + counts.duplicated);
  std::map<std::uint32_t, int> times;
  for (const std::uint32_t instant : delivered) ++times[instant];
  std::uint64_t twice = 0;
  for (const auto& [instant, n] : times) {
    EXPECT_LE(n, 2) << "instant " << instant;
    twice += n == 2;
  }
  EXPECT_EQ(twice, counts.duplicated);
  EXPECT_EQ(times.size(), sent - counts.dropped);  // what was not dropped came, once at least
  std::uint64_t inversions = 0;
  for (std::size_t i = 1; i < delivered.size(); ++i) inversions += delivered[i] < delivered[i - 1];
  EXPECT_GE(inversions, counts.reordered / 2);
}

TEST(FaultInjectingParticipant, TheSameSeedMeetsTheSameFaults) {
  const FaultSpec spec = ParseFaultSpec("reorder=0.3,duplicate=0.2,drop=0.1,seed=11");
  const auto first = Deliveries(spec, 200);
  EXPECT_EQ(Deliveries(spec, 200), first);
  FaultSpec other = spec;
  other.seed = 12;
  EXPECT_NE(Deliveries(other, 200), first);
}

TEST(FaultInjectingParticipant, DelaysWithinTheRangeAndWakesDispatch) {
  auto network = CreateInProcessNetwork();
  auto sender = CreateInProcessParticipant(network, {1, "sender"});
  auto receiver = WithFaults(CreateInProcessParticipant(network, {1, "receiver"}),
                             ParseFaultSpec("delay=30..60"));
  using Clock = std::chrono::steady_clock;
  Clock::time_point delivered_at;
  const Qos qos = QosFor(QosProfile::kLockstep);
  auto reader =
      receiver->CreateReader<Tick>("ticks", qos, [&](const Tick&) { delivered_at = Clock::now(); });
  auto writer = sender->CreateWriter<Tick>("ticks", qos);
  Tick tick;
  const Clock::time_point sent_at = Clock::now();
  writer.Write(tick);
  EXPECT_EQ(receiver->Dispatch(0ms), 0U);  // taken from the network and held
  // One Dispatch() with a long timeout: the timer must wake it when the sample is due.
  EXPECT_EQ(receiver->Dispatch(5s), 1U);
  const auto waited = delivered_at - sent_at;
  EXPECT_GE(waited, 30ms);
  EXPECT_LT(waited, 2s);  // woken by the timer, not by the 5 s timeout
  EXPECT_EQ(receiver->counts().delayed, 1U);
}

TEST(FaultInjectingParticipant, LeavesOutTheTopicsNotNamed) {
  FaultSpec spec = ParseFaultSpec("drop=1,topics=other");
  EXPECT_EQ(Deliveries(spec, 50).size(), 50U);  // the readers of "ticks" meet no fault
  spec.topics = "tick";
  EXPECT_EQ(Deliveries(spec, 50).size(), 0U);
}

}  // namespace
}  // namespace viewplan::transport
