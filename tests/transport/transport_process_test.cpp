// Two processes on loopback: this test (one vendor) and viewplan_echo_peer (the vendor of
// VIEWPLAN_ECHO_PEER: the same build by default, the other vendor's for the cross-vendor
// tests). Every wire type travels here -> peer -> here, so both vendors' readers and
// writers handle every type; QoS mismatches across the process boundary are reported.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include "transport_test_support.hpp"
#include "viewplan/transport/transport.hpp"
#include "viewplan/wire/all_types.hpp"
#include "wire_samples.hpp"

extern char** environ;

namespace viewplan::transport {
namespace {

using namespace std::chrono_literals;
using testing::MakeSample;
using testing::ToText;
using testing::TypeLabel;
using Tick = wire::viewplan_msgs::msg::Tick;

constexpr auto kMatchTimeout = 30s;

std::string EnvOr(const char* name, const std::string& fallback) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' ? value : fallback;
}

class EchoPeerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = testing::TestDomain(43);
    prefix_ = "echo/" + std::to_string(::getpid()) + "/" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const std::string peer = EnvOr("VIEWPLAN_ECHO_PEER", VIEWPLAN_DEFAULT_ECHO_PEER);
    std::vector<std::string> arguments = {
        peer, "--domain", std::to_string(domain_), "--prefix", prefix_, "--timeout", "120"};
    std::vector<char*> argv;
    for (auto& argument : arguments) argv.push_back(argument.data());
    argv.push_back(nullptr);
    ASSERT_EQ(posix_spawn(&peer_pid_, peer.c_str(), nullptr, nullptr, argv.data(), environ), 0)
        << "cannot start " << peer;
    participant_ = CreateDdsParticipant({domain_, "echo_test"});
  }

  /// False, with the peer's exit status as a test failure, once the peer has exited.
  bool PeerRunning() {
    if (peer_pid_ <= 0) return false;
    int status = 0;
    if (waitpid(peer_pid_, &status, WNOHANG) == 0) return true;
    peer_pid_ = -1;
    ADD_FAILURE() << "echo peer exited early (status " << status << "); its stderr says why";
    return false;
  }

  void TearDown() override {
    participant_.reset();
    if (peer_pid_ <= 0) return;
    kill(peer_pid_, SIGTERM);
    int status = 0;
    waitpid(peer_pid_, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
        << "echo peer did not stop cleanly (status " << status << ")";
  }

  template <class T>
  void ExpectEchoed() {
    SCOPED_TRACE(TypeLabel<T>());
    const Qos qos = QosFor(QosProfile::kRosDefault);  // the peer's: reliable, volatile
    ASSERT_TRUE(PeerRunning());
    auto reader = participant_->CreateReader<T>(prefix_ + "/out/" + TypeLabel<T>(), qos);
    auto writer = participant_->CreateWriter<T>(prefix_ + "/in/" + TypeLabel<T>(), qos);
    ASSERT_TRUE(WaitForMatched(writer, 1, kMatchTimeout)) << "peer's reader never matched";
    ASSERT_TRUE(WaitForMatched(reader, 1, kMatchTimeout)) << "peer's writer never matched";
    // Our endpoints have matched the peer's, but the peer's reader may not yet have matched
    // our writer, and would drop what we write now. One probe that comes back proves both
    // directions; probes are distinct from the samples and skipped in the echo stream.
    const T probe = MakeSample<T>(99);
    ASSERT_TRUE(ProbeUntilEchoed(writer, reader, probe)) << "no echo of a probe";

    std::vector<T> sent;
    for (std::uint32_t seed = 11; seed <= 13; ++seed) {
      sent.push_back(MakeSample<T>(seed));
      ASSERT_FALSE(sent.back() == probe);
      writer.WriteAsIs(sent.back());
    }
    // A late probe may still precede the samples in the echo stream.
    const std::vector<T> received = testing::TakeUntil<T>(
        reader, sent.size(), 10s, [&probe](const T& sample) { return sample == probe; });
    ASSERT_EQ(received.size(), sent.size());
    for (std::size_t i = 0; i < sent.size(); ++i) {
      EXPECT_TRUE(received[i] == sent[i]) << "sample " << i << "\nsent:     " << ToText(sent[i])
                                          << "\nreceived: " << ToText(received[i]);
    }
  }

  /// Writes `probe` every 50 ms until its echo arrives.
  template <class T>
  bool ProbeUntilEchoed(Writer<T>& writer, Reader<T>& reader, const T& probe) {
    const auto deadline = std::chrono::steady_clock::now() + kMatchTimeout;
    while (std::chrono::steady_clock::now() < deadline) {
      writer.WriteAsIs(probe);
      for (int poll = 0; poll < 50; ++poll) {
        if (auto echoed = reader.Take()) return *echoed == probe;
        std::this_thread::sleep_for(1ms);
      }
    }
    return false;
  }

  std::uint32_t domain_ = 0;
  std::string prefix_;
  pid_t peer_pid_ = -1;
  std::unique_ptr<Participant> participant_;
};

TEST_F(EchoPeerTest, EveryWireTypeTravelsToThePeerAndBackUnchanged) {
  // The peer echoes every type but a renamed one (echo_peer.cpp says why).
#define VIEWPLAN_ECHOED(Type)        \
  if (!testing::IsRenamed<Type>()) { \
    ExpectEchoed<Type>();            \
    if (HasFatalFailure()) return;   \
  }
  VIEWPLAN_WIRE_FOR_EACH_TYPE(VIEWPLAN_ECHOED)
#undef VIEWPLAN_ECHOED
}

// A reader in another process that does not acknowledge (stopped) keeps the writers'
// WaitForAcknowledgments() false until its timeout; once it runs again, it acknowledges
// and the wait ends true. What a service waits for before it says DONE (service.cpp).
TEST_F(EchoPeerTest, AStoppedReaderDoesNotAcknowledgeUntilItRunsAgain) {
  const Qos qos = QosFor(QosProfile::kRosDefault);
  auto reader = participant_->CreateReader<Tick>(prefix_ + "/out/" + TypeLabel<Tick>(), qos);
  auto writer = participant_->CreateWriter<Tick>(prefix_ + "/in/" + TypeLabel<Tick>(), qos);
  ASSERT_TRUE(WaitForMatched(writer, 1, kMatchTimeout)) << "peer's reader never matched";
  ASSERT_TRUE(WaitForMatched(reader, 1, kMatchTimeout)) << "peer's writer never matched";
  ASSERT_TRUE(ProbeUntilEchoed(writer, reader, MakeSample<Tick>(99))) << "no echo of a probe";
  ASSERT_TRUE(participant_->WaitForAcknowledgments(10s)) << "the probes were never acknowledged";

  bool acknowledged_while_stopped = true;
  std::chrono::steady_clock::duration waited{};
  {
    ASSERT_EQ(kill(peer_pid_, SIGSTOP), 0);
    // Resumed whatever happens here: TearDown's SIGTERM would never end a stopped peer.
    const std::unique_ptr<pid_t, void (*)(pid_t*)> resume(&peer_pid_,
                                                          [](pid_t* pid) { kill(*pid, SIGCONT); });
    writer.WriteAsIs(MakeSample<Tick>(11));
    const auto before = std::chrono::steady_clock::now();
    acknowledged_while_stopped = participant_->WaitForAcknowledgments(500ms);
    waited = std::chrono::steady_clock::now() - before;
  }
  EXPECT_FALSE(acknowledged_while_stopped);
  EXPECT_GE(waited, 450ms);
  EXPECT_TRUE(participant_->WaitForAcknowledgments(20s));
}

TEST_F(EchoPeerTest, QosMismatchWithThePeerIsReportedAndNothingMatches) {
  // The peer's endpoints are reliable and volatile.
  auto best_effort = participant_->CreateWriter<Tick>(prefix_ + "/in/" + TypeLabel<Tick>(),
                                                      QosFor(QosProfile::kSensorData));
  auto wants_history = participant_->CreateReader<Tick>(prefix_ + "/out/" + TypeLabel<Tick>(),
                                                        QosFor(QosProfile::kLatched));
  const auto deadline = std::chrono::steady_clock::now() + kMatchTimeout;
  while ((best_effort.Status().incompatible_qos == 0 ||
          wants_history.Status().incompatible_qos == 0) &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_GE(best_effort.Status().incompatible_qos, 1);
  EXPECT_GE(wants_history.Status().incompatible_qos, 1);
  EXPECT_EQ(best_effort.Status().matched, 0);
  EXPECT_EQ(wants_history.Status().matched, 0);
}

}  // namespace
}  // namespace viewplan::transport
