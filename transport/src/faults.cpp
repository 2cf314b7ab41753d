// The fault decorator (faults.hpp): each reader keeps the samples it took from the network
// in a queue ordered by release time, and a timer thread of the participant wakes
// Dispatch() when the next of them is due.
#include "viewplan/transport/faults.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <condition_variable>
#include <cstdio>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <queue>
#include <random>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

namespace viewplan::transport {

using Clock = std::chrono::steady_clock;
using detail::PlainType;
using detail::SamplePtr;

// ---------------------------------------------------------------- the spec

bool FaultSpec::none() const {
  return max_delay.count() == 0 && reorder == 0.0 && duplicate == 0.0 && drop == 0.0;
}

namespace {

[[noreturn]] void Refuse(std::string_view part, std::string_view want) {
  throw std::invalid_argument("fault spec: '" + std::string(part) + "': want " + std::string(want));
}

double NumberIn(std::string_view part, std::string_view text, double low, double high,
                std::string_view want) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !(value >= low) ||
      !(value <= high)) {
    Refuse(part, want);
  }
  return value;
}

std::chrono::microseconds Milliseconds(std::string_view part, std::string_view text) {
  if (text.ends_with("ms")) text.remove_suffix(2);
  const double ms = NumberIn(part, text, 0.0, 60'000.0, "milliseconds, 0-60000");
  return std::chrono::microseconds(static_cast<std::int64_t>(ms * 1000.0 + 0.5));
}

void ReadDelay(FaultSpec& spec, std::string_view part, std::string_view value) {
  const std::size_t dots = value.find("..");
  spec.min_delay = Milliseconds(part, value.substr(0, dots));
  spec.max_delay =
      dots == std::string_view::npos ? spec.min_delay : Milliseconds(part, value.substr(dots + 2));
  if (spec.max_delay < spec.min_delay) Refuse(part, "MIN..MAX with MIN <= MAX");
}

void ReadPart(FaultSpec& spec, std::string_view part) {
  const std::size_t equals = part.find('=');
  if (equals == std::string_view::npos) Refuse(part, "NAME=VALUE");
  const std::string_view name = part.substr(0, equals);
  const std::string_view value = part.substr(equals + 1);
  constexpr std::string_view kProbability = "a probability, 0-1";
  if (name == "delay") {
    ReadDelay(spec, part, value);
  } else if (name == "reorder") {
    spec.reorder = NumberIn(part, value, 0.0, 1.0, kProbability);
  } else if (name == "duplicate") {
    spec.duplicate = NumberIn(part, value, 0.0, 1.0, kProbability);
  } else if (name == "drop") {
    spec.drop = NumberIn(part, value, 0.0, 1.0, kProbability);
  } else if (name == "seed") {
    const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), spec.seed);
    if (error != std::errc() || end != value.data() + value.size()) Refuse(part, "seed=N, N >= 0");
  } else if (name == "topics") {
    if (value.empty()) Refuse(part, "topics=TEXT, a part of the topic names to meet faults");
    spec.topics = value;
  } else {
    Refuse(part, "one of delay, reorder, duplicate, drop, seed, topics");
  }
}

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", value);
  return text;
}

}  // namespace

FaultSpec ParseFaultSpec(std::string_view text) {
  FaultSpec spec;
  if (text.empty() || text == "none") return spec;
  while (true) {
    const std::size_t comma = text.find(',');
    ReadPart(spec, text.substr(0, comma));
    if (comma == std::string_view::npos) return spec;
    text.remove_prefix(comma + 1);
  }
}

std::string Describe(const FaultSpec& spec) {
  if (spec.none()) return "none";
  const auto ms = [](std::chrono::microseconds delay) {
    return Number(static_cast<double>(delay.count()) / 1000.0);
  };
  return "delay=" + ms(spec.min_delay) + ".." + ms(spec.max_delay) +
         ",reorder=" + Number(spec.reorder) + ",duplicate=" + Number(spec.duplicate) +
         ",drop=" + Number(spec.drop) + ",seed=" + std::to_string(spec.seed) +
         (spec.topics.empty() ? "" : ",topics=" + spec.topics);
}

std::string Describe(const FaultCounts& counts) {
  return std::to_string(counts.samples) + " samples: " + std::to_string(counts.delayed) +
         " delayed, " + std::to_string(counts.reordered) + " reordered, " +
         std::to_string(counts.duplicated) + " duplicated, " + std::to_string(counts.dropped) +
         " dropped";
}

// ---------------------------------------------------------------- the participant's state

namespace detail {

/// Calls a notifier at the times it is given, from a thread of its own.
class WakeTimer {
 public:
  explicit WakeTimer(std::shared_ptr<DataNotifier> notifier)
      : notifier_(std::move(notifier)), thread_([this] { Run(); }) {}
  ~WakeTimer() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    changed_.notify_all();
    thread_.join();
  }
  WakeTimer(const WakeTimer&) = delete;
  WakeTimer& operator=(const WakeTimer&) = delete;

  void At(Clock::time_point when) {
    {
      std::lock_guard lock(mutex_);
      times_.push(when);
    }
    changed_.notify_all();
  }

 private:
  void Run() {
    std::unique_lock lock(mutex_);
    while (!stopping_) {
      if (times_.empty()) {
        changed_.wait(lock);
      } else if (Clock::now() >= times_.top()) {
        times_.pop();
        notifier_->Notify();
      } else {
        // A copy: At() may grow the queue while this waits, and a reference into it with it.
        const Clock::time_point next = times_.top();
        changed_.wait_until(lock, next);
      }
    }
  }

  std::shared_ptr<DataNotifier> notifier_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::priority_queue<Clock::time_point, std::vector<Clock::time_point>, std::greater<>> times_;
  bool stopping_ = false;
  std::thread thread_;  // last: it starts when the members above are ready
};

struct FaultState {
  explicit FaultState(std::shared_ptr<DataNotifier> notifier) : timer(std::move(notifier)) {}

  WakeTimer timer;
  std::atomic<std::uint64_t> samples{0}, delayed{0}, reordered{0}, duplicated{0}, dropped{0};
};

}  // namespace detail

// ---------------------------------------------------------------- a reader

namespace {

/// FNV-1a: a reader's seed, the same in every build and run.
std::uint64_t SeedOf(std::uint64_t seed, std::string_view participant, std::string_view topic) {
  std::uint64_t hash = 14695981039346656037ULL ^ seed;
  for (std::string_view text : {participant, std::string_view("/", 1), topic}) {
    for (const char c : text) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  }
  return hash;
}

class FaultyReader final : public detail::ReaderBackend {
 public:
  FaultyReader(std::unique_ptr<detail::ReaderBackend> inner, const PlainType& type,
               const FaultSpec& spec, std::uint64_t seed, std::shared_ptr<detail::FaultState> state)
      : inner_(std::move(inner)),
        type_(type),
        spec_(spec),
        random_(seed),
        state_(std::move(state)),
        scratch_(type.create(), type.destroy) {}

  bool Take(void* sample) override {
    const Clock::time_point now = Clock::now();
    while (inner_->Take(scratch_.get())) Admit(now);
    if (held_ && now >= held_->until) ReleaseHeld(now);  // no next sample came in time
    if (pending_.empty() || pending_.begin()->first.first > now) return false;
    auto node = pending_.extract(pending_.begin());
    type_.move(node.mapped().get(), sample);
    return true;
  }

  EndpointStatus Status() const override { return inner_->Status(); }
  Guid guid() const override { return inner_->guid(); }

 private:
  struct Held {
    SamplePtr sample;
    Clock::time_point until;
  };

  /// What happens to the sample just taken into scratch_ (faults.hpp).
  void Admit(Clock::time_point now) {
    ++state_->samples;
    if (Chance(spec_.drop)) {
      ++state_->dropped;
      return;
    }
    SamplePtr sample(type_.create(), type_.destroy);
    type_.move(scratch_.get(), sample.get());
    if (Chance(spec_.duplicate)) {
      ++state_->duplicated;
      SamplePtr copy(type_.create(), type_.destroy);
      type_.copy(sample.get(), copy.get());
      Schedule(std::move(copy), now + Delay());
    }
    const Clock::time_point release = now + Delay();
    const bool hold = !held_ && Chance(spec_.reorder);
    if (!hold) Schedule(std::move(sample), release);
    if (held_) {
      ReleaseHeld(release);  // right after this one: the two have swapped
    } else if (hold) {
      ++state_->reordered;
      const Clock::time_point until = release + spec_.max_delay + kLongestHold;
      held_ = Held{std::move(sample), until};
      state_->timer.At(until);
    }
  }

  void Schedule(SamplePtr sample, Clock::time_point release) {
    pending_.emplace(std::make_pair(release, order_++), std::move(sample));
    state_->timer.At(release);
  }

  void ReleaseHeld(Clock::time_point release) {
    Schedule(std::move(held_->sample), release);
    held_.reset();
  }

  std::chrono::microseconds Delay() {
    std::chrono::microseconds delay = spec_.min_delay;
    if (spec_.max_delay > spec_.min_delay) {
      std::uniform_int_distribution<std::int64_t> draw(spec_.min_delay.count(),
                                                       spec_.max_delay.count());
      delay = std::chrono::microseconds(draw(random_));
    }
    if (delay.count() > 0) ++state_->delayed;
    return delay;
  }

  bool Chance(double probability) {
    return probability > 0.0 &&
           std::uniform_real_distribution<double>(0.0, 1.0)(random_) < probability;
  }

  std::unique_ptr<detail::ReaderBackend> inner_;
  const PlainType& type_;
  FaultSpec spec_;
  std::mt19937_64 random_;
  std::shared_ptr<detail::FaultState> state_;
  SamplePtr scratch_;
  // Release time, then the order they were scheduled in: equal times keep that order.
  std::map<std::pair<Clock::time_point, std::uint64_t>, SamplePtr> pending_;
  std::uint64_t order_ = 0;
  std::optional<Held> held_;  // a sample waiting for the next one (reorder)
};

}  // namespace

// ---------------------------------------------------------------- the participant

FaultInjectingParticipant::FaultInjectingParticipant(std::unique_ptr<Participant> inner,
                                                     const FaultSpec& spec)
    : Participant(inner->options()), inner_(std::move(inner)), spec_(spec) {
  // One registry for both: the backends inner_ creates notify it, and Dispatch() waits on it.
  Participant::registry_ = inner_->registry_;
  state_ = std::make_shared<detail::FaultState>(notifier());
}

FaultInjectingParticipant::~FaultInjectingParticipant() = default;

FaultCounts FaultInjectingParticipant::counts() const {
  return {state_->samples, state_->delayed, state_->reordered, state_->duplicated, state_->dropped};
}

std::unique_ptr<detail::WriterBackend> FaultInjectingParticipant::CreateWriterBackend(
    const std::string& topic, const detail::PlainType& type, const Qos& qos) {
  return inner_->CreateWriterBackend(topic, type, qos);
}

std::unique_ptr<detail::ReaderBackend> FaultInjectingParticipant::CreateReaderBackend(
    const std::string& topic, const detail::PlainType& type, const Qos& qos) {
  auto inner = inner_->CreateReaderBackend(topic, type, qos);
  if (topic.find(spec_.topics) == std::string::npos) return inner;
  return std::make_unique<FaultyReader>(std::move(inner), type, spec_,
                                        SeedOf(spec_.seed, options().name, topic), state_);
}

std::unique_ptr<FaultInjectingParticipant> WithFaults(std::unique_ptr<Participant> inner,
                                                      const FaultSpec& spec) {
  return std::make_unique<FaultInjectingParticipant>(std::move(inner), spec);
}

}  // namespace viewplan::transport
