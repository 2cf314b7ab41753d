// viewplan_echo_peer: the far end of the two-process transport tests. For every wire type
// it reads <prefix>/in/<type> and writes each sample back unchanged on <prefix>/out/<type>,
// until SIGTERM or SIGINT (exit 0) or --timeout seconds (exit 3). Built with either
// vendor, it is what makes the cross-vendor test cross vendors.
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "viewplan/transport/transport.hpp"
#include "viewplan/wire/all_types.hpp"
#include "wire_samples.hpp"

namespace {

namespace transport = viewplan::transport;

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

/// One echoed type. Samples wait until the echo writer has matched a reader: the far
/// side's reader may have matched our writer's announcement before our writer matched it,
/// and a volatile writer drops what it writes to nobody.
struct EchoBase {
  virtual ~EchoBase() = default;
  virtual void Flush() = 0;
};

template <class T>
struct Echo final : EchoBase {
  Echo(transport::Participant& participant, const std::string& prefix)
      : writer(participant.CreateWriter<T>(prefix + "/out/" + viewplan::testing::TypeLabel<T>(),
                                           transport::QosFor(transport::QosProfile::kRosDefault))),
        reader(
            participant.CreateReader<T>(prefix + "/in/" + viewplan::testing::TypeLabel<T>(),
                                        transport::QosFor(transport::QosProfile::kRosDefault),
                                        [this](const T& sample) { pending.push_back(sample); })) {}

  void Flush() override {
    if (pending.empty() || writer.Status().matched == 0) return;
    for (const T& sample : pending) writer.WriteAsIs(sample);
    pending.clear();
  }

  transport::Writer<T> writer;
  std::vector<T> pending;
  transport::Reader<T> reader;
};

void Usage() {
  std::fprintf(stderr,
               "usage: viewplan_echo_peer --domain ID --prefix TOPIC_PREFIX [--timeout SECONDS]\n");
}

}  // namespace

int main(int argc, char** argv) {
  long domain = -1;
  std::string prefix;
  long timeout_s = 120;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--domain")
      domain = std::strtol(argv[i + 1], nullptr, 10);
    else if (flag == "--prefix")
      prefix = argv[i + 1];
    else if (flag == "--timeout")
      timeout_s = std::strtol(argv[i + 1], nullptr, 10);
    else {
      Usage();
      return 2;
    }
  }
  if (domain < 0 || domain > 232 || prefix.empty() || timeout_s <= 0) {
    Usage();
    return 2;
  }
  std::signal(SIGTERM, OnSignal);
  std::signal(SIGINT, OnSignal);
  try {
    auto participant =
        transport::CreateDdsParticipant({static_cast<std::uint32_t>(domain), "echo_peer"});
    std::vector<std::unique_ptr<EchoBase>> echoes;
    // Not a renamed type: it shares its wire name with another, which one participant cannot
    // use at once (Humble's ros_discovery_info; foreign_ros2_graph carries it across vendors).
#define VIEWPLAN_ECHO(Type)                                               \
  if (!viewplan::testing::IsRenamed<Type>()) {                            \
    echoes.push_back(std::make_unique<Echo<Type>>(*participant, prefix)); \
  }
    VIEWPLAN_WIRE_FOR_EACH_TYPE(VIEWPLAN_ECHO)
#undef VIEWPLAN_ECHO
    std::printf("echo_peer (%s): echoing %zu types on domain %ld under %s\n",
                std::string(transport::DdsVendorName()).c_str(), echoes.size(), domain,
                prefix.c_str());
    std::fflush(stdout);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_s);
    while (!g_stop) {
      if (std::chrono::steady_clock::now() > deadline) {
        std::fprintf(stderr, "echo_peer: timed out after %ld s\n", timeout_s);
        return 3;
      }
      participant->Dispatch(std::chrono::milliseconds(20));
      for (auto& echo : echoes) echo->Flush();
    }
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "echo_peer: %s\n", error.what());
    return 1;
  }
}
