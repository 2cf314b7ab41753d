// A sample off the network: DDS lets any participant on the domain write any topic (docs/
// reliability.md), so any bytes may arrive as any of the run's types. The first byte picks
// the type; the rest are decoded as its serialized payload (transport::CdrDeserialize, the
// decoder `viewplan replay` reads run.mcap's messages with), then checked as a service
// checks what it takes (services::SampleChecks), in an S3 run of the paper's dynamic
// scenario and an S4 run of its multi-object one. The decoder takes the bytes or throws
// std::invalid_argument; a check passes the sample or says why not (a reason, never
// empty); never a crash, a hang or another exception.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>

#include "viewplan/services/sample_checks.hpp"
#include "viewplan/transport/cdr_deserialize.hpp"

namespace {

namespace core = viewplan::core;
namespace services = viewplan::services;
namespace msg = viewplan::wire::viewplan_msgs::msg;

services::RunSettings Settings(core::Strategy strategy, core::Scenario scenario) {
  services::RunSettings settings;
  settings.strategy = strategy;
  settings.scenario = std::move(scenario);
  return settings;
}

const services::SampleChecks& Checks(bool s4) {
  static const services::SampleChecks s3_checks(
      Settings(core::Strategy::kS3, core::PaperDynamicScenario()));
  static const services::SampleChecks s4_checks(
      Settings(core::Strategy::kS4, core::PaperMultiObjectScenario()));
  return s4 ? s4_checks : s3_checks;
}

template <class T, class Check>
void DecodeAndCheck(const std::uint8_t* data, std::size_t size, Check check) {
  T sample;
  try {
    sample = viewplan::transport::CdrDeserialize<T>(data, size);
  } catch (const std::invalid_argument&) {
    return;  // not a sample of the type: the decoder's refusal
  }
  const services::Rejection why = check(sample);
  if (why && why->empty()) std::abort();  // a rejection names its reason
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t pick = data[0];
  const services::SampleChecks& checks = Checks(pick & 0x80);
  const auto camera = static_cast<core::CameraIndex>((pick >> 4) & 0x1);
  ++data;
  --size;
  const auto filter = static_cast<std::uint8_t>((pick & 0x0f) - 5);
  switch (pick & 0x0f) {
    case 0:
      DecodeAndCheck<msg::Tick>(data, size, [&](const auto& s) { return checks.Tick(s); });
      break;
    case 1:
      DecodeAndCheck<msg::GroundTruth>(data, size, [&](const auto& s) { return checks.Truth(s); });
      break;
    case 2:
      DecodeAndCheck<msg::StereoMeasurement>(
          data, size, [&](const auto& s) { return checks.Measurement(s, camera); });
      break;
    case 3:
      DecodeAndCheck<msg::ViewCommand>(data, size,
                                       [&](const auto& s) { return checks.Command(s, camera); });
      break;
    case 4:
      DecodeAndCheck<msg::TaskBid>(data, size, [&](const auto& s) { return checks.Bid(s); });
      break;
    case 5:  // the coupled filter's, the localization filter's, the tracker's
    case 6:
    case 7:
      DecodeAndCheck<msg::Estimate>(data, size,
                                    [&](const auto& s) { return checks.Estimate(s, filter); });
      break;
    case 8:
      DecodeAndCheck<msg::RunControl>(data, size, [&](const auto& s) { return checks.Control(s); });
      break;
    default:
      break;
  }
  return 0;
}
