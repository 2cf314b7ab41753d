// A ROS 2 teleoperation node's part, with upstream-generated types: publishes a camera's
// pan/tilt as sensor_msgs/JointState on rt/<ns>/camera/<name>/external_command, 20 times
// a second; every fifth sample is invalid (NaN pan, or a tilt outside the head's range),
// so the camera must reject and count some.
//
//   ros2_teleop --domain D --camera tele --pan 0.5 --tilt -0.1 [--duration 10]
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <thread>

#include "viewplan/transport/transport.hpp"
#include "viewplan/wire/sensor_msgs/msg/JointState.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ros2_teleop: commands a camera of a viewplan run as a ROS 2 node would"};
  std::uint32_t domain = 0;
  std::string ns = "/viewplan", camera = "tele";
  double pan = 0.0, tilt = 0.0, duration = 10.0;
  app.add_option("--domain", domain, "DDS domain of the run")->required();
  app.add_option("--namespace", ns, "ROS namespace of the run");
  app.add_option("--camera", camera, "wide or tele");
  app.add_option("--pan", pan, "[rad]");
  app.add_option("--tilt", tilt, "[rad]");
  app.add_option("--duration", duration, "seconds to publish");
  CLI11_PARSE(app, argc, argv);

  auto participant = viewplan::transport::CreateDdsParticipant({domain, "ros2_teleop"});
  auto writer = participant->CreateWriter<viewplan::wire::sensor_msgs::msg::JointState>(
      "rt" + ns + "/camera/" + camera + "/external_command",
      viewplan::transport::QosFor(viewplan::transport::QosProfile::kRosDefault));
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(duration);
  int sent = 0, invalid = 0;
  for (int i = 0; std::chrono::steady_clock::now() < end; ++i) {
    viewplan::wire::sensor_msgs::msg::JointState command;
    command.header.stamp = viewplan::transport::detail::WallClockNow();
    command.name = {camera + "_pan", camera + "_tilt"};
    command.position = {pan, tilt};
    if (i % 5 == 4) {
      command.position = (i % 10 == 4) ? std::vector<double>{std::nan(""), tilt}
                                       : std::vector<double>{pan, 3.0};  // tilt 172 deg
      ++invalid;
    }
    writer.WriteAsIs(command);
    ++sent;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::printf("ros2_teleop: sent %d commands, %d of them invalid\n", sent, invalid);
  return 0;
}
