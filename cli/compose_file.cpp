#include "compose_file.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <exception>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <vector>

#include "services_list.hpp"
#include "viewplan/services/service_registry.hpp"

namespace viewplan::cli {

namespace {

/// A container per service: "camera/wide" runs in "camera-wide".
std::string ContainerOf(const std::string& service) {
  std::string name = service;
  std::replace(name.begin(), name.end(), '/', '-');
  return name;
}

std::string CommandOf(const services::ServiceSpec& spec) {
  std::string command = spec.executable;
  for (const std::string& argument : spec.arguments) command += ' ' + argument;
  return command;
}

/// The containers, the supervisor first, each with its command.
std::vector<std::pair<std::string, std::string>> Containers(const ComposeOptions& options,
                                                            const std::string& scenario) {
  const services::RunSettings& settings = options.settings;
  const std::string strategy = core::StrategyName(settings.strategy);
  std::vector<std::pair<std::string, std::string>> containers{
      {"supervisor",
       ">-\n      viewplan run --external-services --no-figures --out /results\n"
       "      --scenario " +
           scenario + "\n      --strategy " + strategy +
           " --seed ${VIEWPLAN_SEED:-1} --domain ${VIEWPLAN_DOMAIN:-7}"}};
  for (const services::ServiceSpec& spec :
       services::ServicesOf(settings.strategy, settings.scenario)) {
    const bool recorder = spec.executable == "viewplan_recorder";
    containers.emplace_back(ContainerOf(spec.name),
                            CommandOf(spec) + (recorder ? " --out /results" : ""));
  }
  return containers;
}

void WriteHeader(std::ostream& out, const ComposeOptions& options, std::size_t count) {
  const services::RunSettings& settings = options.settings;
  const std::string file = std::filesystem::path(settings.scenario_path).filename().string();
  out << "# One viewplan run, every service in its own container (docs/deploy.md):\n# "
      << core::StrategyName(settings.strategy) << " on " << file << ", " << count - 1
      << " services and the supervisor. Written by\n"
      << "#   viewplan compose --scenario " << settings.scenario_path << " --strategy "
      << core::StrategyName(settings.strategy)
      << (options.vendor == "cyclonedds" ? "" : " --vendor " + options.vendor) << "\n"
      << "# edit that command, not this file.\n#\n"
      << "#   podman build -f docker/Dockerfile --build-arg VIEWPLAN_DDS=" << options.vendor
      << " -t localhost/viewplan:" << options.vendor << " .\n"
      << "#   VIEWPLAN_RESULTS=$PWD/results/compose podman-compose -f THIS_FILE up\n"
      << "#   (docker compose -f THIS_FILE up works the same)\n#\n"
      << "# Settings, from the environment (defaults after \":-\"):\n"
      << "#   VIEWPLAN_DDS       cyclonedds | fastdds: which image, and so which vendor\n"
      << "#   VIEWPLAN_SEED, VIEWPLAN_DOMAIN\n"
      << "#   VIEWPLAN_SCENARIOS the host's folder that holds " << file
      << " (default: ../scenarios,\n"
      << "#                      from this file's folder)\n"
      << "#   VIEWPLAN_RESULTS   the host folder the results are written to; it must be writable\n"
      << "#                      by the containers' user (uid 10001)\n"
      << "# Another scenario or strategy has other services: write its own file with `viewplan\n"
      << "# compose`. The supervisor waits for every service to report READY, starts the run and\n"
      << "# stops it when the recorder is done; every container then exits and `up` returns. The\n"
      << "# supervisor's exit code is the run's (0: results complete in VIEWPLAN_RESULTS).\n";
}

std::string Stack(const ComposeOptions& options) {
  const services::RunSettings& settings = options.settings;
  const std::string scenario = "/etc/viewplan/scenarios/" +
                               std::filesystem::path(settings.scenario_path).filename().string();
  const auto containers = Containers(options, scenario);
  std::ostringstream out;
  WriteHeader(out, options, containers.size());
  // The scenarios' and the DDS configurations' folders, indented by `indent`.
  const auto volumes = [](const std::string& indent) {
    return indent + "- ${VIEWPLAN_SCENARIOS:-../scenarios}:/etc/viewplan/scenarios:ro\n" + indent +
           "- ./dds:/etc/viewplan/dds:ro\n";
  };
  out << "x-viewplan: &viewplan\n"
      << "  image: localhost/viewplan:${VIEWPLAN_DDS:-" << options.vendor << "}\n"
      << "  environment:\n"
      << "    CYCLONEDDS_URI: file:///etc/viewplan/dds/cyclonedds.xml\n"
      << "    FASTRTPS_DEFAULT_PROFILES_FILE: /etc/viewplan/dds/fastdds.xml\n"
      << "    # Every service reads its run settings from VIEWPLAN_<SETTING> when not given on "
         "its\n"
      << "    # command line (the one field list, services/runtime/include/viewplan/services/\n"
      << "    # run_settings.hpp).\n"
      << "    VIEWPLAN_SCENARIO: " << scenario << "\n"
      << "    VIEWPLAN_STRATEGY: " << core::StrategyName(settings.strategy) << "\n"
      << "    VIEWPLAN_SEED: ${VIEWPLAN_SEED:-1}\n"
      << "    VIEWPLAN_DOMAIN: ${VIEWPLAN_DOMAIN:-7}\n"
      << "  volumes:\n"
      << volumes("    ") << "  restart: \"no\"\n\nservices:\n";
  for (const auto& [name, command] : containers) {
    out << "  " << name << ":\n    <<: *viewplan\n";
    if (command.find("--out /results") != std::string::npos) {
      out << "    volumes:\n"
          << volumes("      ") << "      - ${VIEWPLAN_RESULTS:-../results/compose}:/results\n";
    }
    out << "    command: " << command << "\n";
  }
  return out.str();
}

std::string SecureOverlay(const ComposeOptions& options) {
  const auto containers = Containers(options, "");
  std::ostringstream out;
  out << "# DDS Security for the compose stack of\n#   viewplan compose --scenario "
      << options.settings.scenario_path << " --strategy "
      << core::StrategyName(options.settings.strategy) << "\n"
      << "# (docs/reliability.md), written by the same command with --secure: added to it, every\n"
      << "# container takes its own identity, named as the container, from a profile made for\n"
      << "# it (deploy/security/make-security.sh makes those of S1-S3's services):\n#\n"
      << "#   deploy/security/make-security.sh deploy/security/profile --layout network \\\n"
      << "#     --path-in-config /etc/viewplan/security --owner 10001\n"
      << "#   podman-compose -f STACK_FILE -f THIS_FILE up\n#\n"
      << "# Cyclone DDS image only: Fast DDS 2.9.1's secure discovery across containers stalls\n"
      << "# (docs/reliability.md). VIEWPLAN_SECURITY: the profile's host folder (default\n"
      << "# deploy/security/profile).\n"
      << "x-profile: &profile ${VIEWPLAN_SECURITY:-./security/profile}:/etc/viewplan/security:ro\n"
      << "# Each container's volumes are added to those the stack gives it.\n"
      << "services:\n";
  for (const auto& [name, command] : containers) {
    out << "  " << name << ":\n    environment:\n"
        << "      CYCLONEDDS_URI: file:///etc/viewplan/dds/cyclonedds.xml,"
           "file:///etc/viewplan/security/cyclonedds/"
        << name << ".xml\n"
        << "      FASTRTPS_DEFAULT_PROFILES_FILE: /etc/viewplan/security/fastdds/" << name
        << ".xml\n    volumes: [*profile]\n";
  }
  return out.str();
}

}  // namespace

CLI::App* AddComposeCommand(CLI::App& app, ComposeOptions& options) {
  CLI::App* command = AddRunDescriptionCommand(
      app, "compose",
      "print the compose file of a run (every service in its own container: docs/deploy.md) "
      "for a scenario and strategy",
      options.settings);
  command->add_option("--vendor", options.vendor, "the image it runs by default")
      ->check(CLI::IsMember({"cyclonedds", "fastdds"}))
      ->capture_default_str();
  command->add_flag("--secure", options.secure,
                    "print its DDS Security overlay instead (added with a second -f)");
  return command;
}

std::string ComposeFile(const ComposeOptions& options) {
  return options.secure ? SecureOverlay(options) : Stack(options);
}

int WriteComposeFile(ComposeOptions& options) {
  if (!LoadRunDescription("compose", options.settings)) return 2;
  std::cout << ComposeFile(options);
  return 0;
}

}  // namespace viewplan::cli
