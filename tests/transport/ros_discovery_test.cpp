// ROS 2's discovery variables read as rcl reads them (transport/ros_discovery.hpp).
#include "viewplan/transport/ros_discovery.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <initializer_list>
#include <map>
#include <optional>
#include <string>

namespace viewplan::transport {
namespace {

using Range = RosDiscovery::Range;

/// Sets the ROS discovery variables for one test (unset where not given), and puts back
/// what was there.
class RosEnvironment {
 public:
  RosEnvironment(std::initializer_list<std::pair<const char*, const char*>> values) {
    for (const char* name : kNames) {
      const char* before = std::getenv(name);
      saved_[name] = before ? std::optional<std::string>(before) : std::nullopt;
      unsetenv(name);
    }
    for (const auto& [name, value] : values) setenv(name, value, 1);
  }
  RosEnvironment(const RosEnvironment&) = delete;
  RosEnvironment& operator=(const RosEnvironment&) = delete;
  ~RosEnvironment() {
    for (const auto& [name, before] : saved_) {
      if (before) {
        setenv(name.c_str(), before->c_str(), 1);
      } else {
        unsetenv(name.c_str());
      }
    }
  }

 private:
  static constexpr const char* kNames[] = {"ROS_AUTOMATIC_DISCOVERY_RANGE", "ROS_STATIC_PEERS",
                                           "ROS_LOCALHOST_ONLY", "ROS_DOMAIN_ID"};
  std::map<std::string, std::optional<std::string>> saved_;
};

TEST(RosDiscovery, UnsetOrEmptyIsSubnetWithoutPeers) {
  {
    const RosEnvironment none({});
    EXPECT_EQ(RosDiscoveryFromEnvironment(), RosDiscovery{});
  }
  const RosEnvironment empty({{"ROS_AUTOMATIC_DISCOVERY_RANGE", ""}, {"ROS_STATIC_PEERS", ""}});
  EXPECT_EQ(RosDiscoveryFromEnvironment(), RosDiscovery{});
}

TEST(RosDiscovery, EachRangeAndAnUnknownOneAsLocalhostWithAWarning) {
  for (const auto& [text, range] :
       std::map<std::string, Range>{{"SUBNET", Range::kSubnet},
                                    {"LOCALHOST", Range::kLocalhost},
                                    {"OFF", Range::kOff},
                                    {"SYSTEM_DEFAULT", Range::kSystemDefault}}) {
    const RosEnvironment environment({{"ROS_AUTOMATIC_DISCOVERY_RANGE", text.c_str()}});
    const RosDiscovery discovery = RosDiscoveryFromEnvironment();
    EXPECT_EQ(discovery.range, range) << text;
    EXPECT_STREQ(RangeName(discovery.range), text.c_str());
    EXPECT_TRUE(discovery.warnings.empty()) << text;
  }
  const RosEnvironment environment({{"ROS_AUTOMATIC_DISCOVERY_RANGE", "localhost"}});
  const RosDiscovery discovery = RosDiscoveryFromEnvironment();
  EXPECT_EQ(discovery.range, Range::kLocalhost);  // rcl compares case-sensitively
  ASSERT_EQ(discovery.warnings.size(), 1u);
  EXPECT_NE(discovery.warnings[0].find("'localhost'"), std::string::npos);
}

TEST(RosDiscovery, StaticPeersAreSplitOnSemicolonsAndKeptOnlyWhereRclUsesThem) {
  {
    const RosEnvironment environment({{"ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST"},
                                      {"ROS_STATIC_PEERS", "10.0.0.2;;robot.local;"}});
    const RosDiscovery discovery = RosDiscoveryFromEnvironment();
    EXPECT_EQ(discovery.static_peers, (std::vector<std::string>{"10.0.0.2", "robot.local"}));
  }
  {
    const RosEnvironment environment({{"ROS_STATIC_PEERS", "10.0.0.2"}});  // SUBNET
    EXPECT_EQ(RosDiscoveryFromEnvironment().static_peers, std::vector<std::string>{"10.0.0.2"});
  }
  for (const char* range : {"OFF", "SYSTEM_DEFAULT"}) {
    const RosEnvironment environment(
        {{"ROS_AUTOMATIC_DISCOVERY_RANGE", range}, {"ROS_STATIC_PEERS", "10.0.0.2"}});
    const RosDiscovery discovery = RosDiscoveryFromEnvironment();
    EXPECT_TRUE(discovery.static_peers.empty()) << range;
    EXPECT_EQ(discovery.warnings.size(), 1u) << range;
  }
}

TEST(RosDiscovery, LocalhostOnlyWinsAndDropsThePeers) {
  const RosEnvironment environment({{"ROS_LOCALHOST_ONLY", "1"},
                                    {"ROS_AUTOMATIC_DISCOVERY_RANGE", "SUBNET"},
                                    {"ROS_STATIC_PEERS", "10.0.0.2"}});
  const RosDiscovery discovery = RosDiscoveryFromEnvironment();
  EXPECT_EQ(discovery.range, Range::kLocalhost);
  EXPECT_TRUE(discovery.static_peers.empty());
  EXPECT_EQ(discovery.warnings.size(), 1u);
  const RosEnvironment zero(
      {{"ROS_LOCALHOST_ONLY", "0"}, {"ROS_AUTOMATIC_DISCOVERY_RANGE", "OFF"}});
  EXPECT_EQ(RosDiscoveryFromEnvironment().range, Range::kOff);
}

TEST(RosDiscovery, DomainIdIsOptionalAndChecked) {
  {
    const RosEnvironment environment({});
    EXPECT_EQ(RosDomainIdFromEnvironment(), std::nullopt);
  }
  {
    const RosEnvironment environment({{"ROS_DOMAIN_ID", ""}});
    EXPECT_EQ(RosDomainIdFromEnvironment(), std::nullopt);
  }
  {
    const RosEnvironment environment({{"ROS_DOMAIN_ID", "42"}});
    EXPECT_EQ(RosDomainIdFromEnvironment(), 42u);
  }
  for (const char* bad : {"-1", "233", "4x", " 4"}) {
    const RosEnvironment environment({{"ROS_DOMAIN_ID", bad}});
    try {
      RosDomainIdFromEnvironment();
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find("ROS_DOMAIN_ID"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace viewplan::transport
