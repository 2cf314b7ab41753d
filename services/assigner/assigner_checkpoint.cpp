#include "assigner_checkpoint.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "viewplan/services/results.hpp"

namespace viewplan::services {

namespace {

constexpr const char* kMagic = "viewplan-assigner-checkpoint-1";

}  // namespace

void WriteAssignerCheckpoint(const std::string& path, const RunSettings& settings,
                             const AssignerCheckpoint& checkpoint) {
  std::ostringstream out;
  out << CheckpointHeader(kMagic, settings) << checkpoint.instant << '\n';
  out << checkpoint.task_of_camera.size();
  for (const int task : checkpoint.task_of_camera) out << ' ' << task;
  out << '\n';
  WriteFileAtomically(path, out.str());
}

std::optional<AssignerCheckpoint> ReadAssignerCheckpoint(const std::string& path,
                                                         const RunSettings& settings) {
  std::ifstream file(path);
  if (!file) return std::nullopt;
  try {
    ReadCheckpointHeader(file, kMagic, settings);
    AssignerCheckpoint checkpoint;
    std::size_t cameras = 0;
    if (!(file >> checkpoint.instant >> cameras) || checkpoint.instant < 0 ||
        cameras != settings.scenario.cameras.size()) {
      throw std::runtime_error("no instant, or not one task per camera of the scenario");
    }
    checkpoint.task_of_camera.resize(cameras);
    for (int& task : checkpoint.task_of_camera) {
      if (!(file >> task) || task < 0) throw std::runtime_error("a camera without its task");
    }
    return checkpoint;
  } catch (const std::runtime_error& error) {
    throw std::runtime_error("checkpoint " + path + ": " + error.what());
  }
}

}  // namespace viewplan::services
