// Faults injected between the network and a participant's readers: delay, reordering,
// duplication and loss, seeded. The kernel of the machines this project is tested on has
// no netem, and DDS itself hands a reliable writer's samples over in order and once; this
// decorator is how the services are tested against what a relay, a bridge or a lossy
// best-effort link can do to them (docs/reliability.md "Delay, reordering, duplication
// and loss, injected").
//
//   auto participant = WithFaults(CreateDdsParticipant(options),
//                                 ParseFaultSpec("delay=0..20,reorder=0.1,seed=3"));
//
// Every sample a reader of the participant takes is first held for a delay drawn
// uniformly from the spec's range. With probability `drop` it is never delivered; with
// probability `duplicate` a second copy follows it, after a delay of its own; with
// probability `reorder` it is held back until the reader's next sample has been delivered
// (the two swap), or for at most the longest delay and kLongestHold when no next sample
// comes. Each reader draws from its own generator, seeded by the spec's seed, the
// participant's name and the topic, so the same samples in the same order meet the same
// faults in every run. Writers are not touched, nor readers of the topics `topics` leaves
// out (a drop of the run's START would only stop the run).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "viewplan/transport/transport.hpp"

namespace viewplan::transport {

struct FaultSpec {
  std::chrono::microseconds min_delay{0};
  std::chrono::microseconds max_delay{0};
  double reorder = 0.0;    ///< probability that a sample swaps with the reader's next one
  double duplicate = 0.0;  ///< probability that a sample is delivered twice
  double drop = 0.0;       ///< probability that a sample is never delivered
  std::uint64_t seed = 1;
  /// Only the readers of topics whose name contains this meet the faults; empty: all.
  std::string topics;

  bool operator==(const FaultSpec&) const = default;
  /// No fault at all: WithFaults() is not needed.
  bool none() const;
};

/// A reordered sample waits at most the spec's longest delay and this long for the
/// reader's next sample; then it is delivered anyway.
inline constexpr std::chrono::milliseconds kLongestHold{50};

/// Reads "delay=MIN..MAX,reorder=P,duplicate=P,drop=P,seed=N,topics=TEXT": any of these,
/// comma separated, in any order; delays in milliseconds (an optional "ms" after each), a
/// single "delay=D" meaning exactly D; probabilities 0-1. "" and "none" are no faults. Throws
/// std::invalid_argument naming the part that is wrong and what is wanted.
FaultSpec ParseFaultSpec(std::string_view text);

/// The spec as ParseFaultSpec() reads it ("none" for no faults).
std::string Describe(const FaultSpec& spec);

/// What the readers of one participant met, summed over its readers.
struct FaultCounts {
  std::uint64_t samples = 0;     ///< taken from the network
  std::uint64_t delayed = 0;     ///< deliveries held for a delay above zero
  std::uint64_t reordered = 0;   ///< held back until the next sample had been delivered
  std::uint64_t duplicated = 0;  ///< delivered a second time
  std::uint64_t dropped = 0;     ///< never delivered
};

/// "1520 samples: 1498 delayed, 151 reordered, 77 duplicated, 0 dropped".
std::string Describe(const FaultCounts& counts);

namespace detail {
struct FaultState;  // the counts and the timer that wakes Dispatch() for held samples
}

/// A participant whose readers meet the spec's faults; everything else is `inner`'s.
class FaultInjectingParticipant final : public Participant {
 public:
  FaultInjectingParticipant(std::unique_ptr<Participant> inner, const FaultSpec& spec);
  ~FaultInjectingParticipant() override;

  FaultCounts counts() const;
  const FaultSpec& spec() const { return spec_; }
  std::string_view backend_name() const override { return inner_->backend_name(); }
  Guid guid() const override { return inner_->guid(); }

 protected:
  std::unique_ptr<detail::WriterBackend> CreateWriterBackend(const std::string& topic,
                                                             const detail::PlainType& type,
                                                             const Qos& qos) override;
  std::unique_ptr<detail::ReaderBackend> CreateReaderBackend(const std::string& topic,
                                                             const detail::PlainType& type,
                                                             const Qos& qos) override;

 private:
  std::unique_ptr<Participant> inner_;
  FaultSpec spec_;
  std::shared_ptr<detail::FaultState> state_;
};

/// `inner` behind the spec's faults.
std::unique_ptr<FaultInjectingParticipant> WithFaults(std::unique_ptr<Participant> inner,
                                                      const FaultSpec& spec);

}  // namespace viewplan::transport
