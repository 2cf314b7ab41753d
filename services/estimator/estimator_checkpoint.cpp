#include "estimator_checkpoint.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "viewplan/services/results.hpp"

namespace viewplan::services {

namespace {

constexpr const char* kMagic = "viewplan-estimator-checkpoint-2";

void WriteState(std::ostream& out, const core::FilterState& state) {
  out << state.has_robot << ' ' << static_cast<int>(state.support) << ' ' << state.dimension()
      << ' ' << state.features.size() << '\n';
  for (const core::FeatureSlot& slot : state.features) {
    out << slot.id << ' ' << static_cast<int>(slot.kind) << ' ' << slot.offset << ' '
        << slot.dimension << ' ' << slot.still << '\n';
  }
  out << std::hexfloat;  // every double exactly
  for (int i = 0; i < state.dimension(); ++i) out << state.mean[i] << ' ';
  out << '\n';
  for (int i = 0; i < state.dimension(); ++i) {
    for (int j = 0; j < state.dimension(); ++j) out << state.covariance(i, j) << ' ';
  }
  out << std::defaultfloat << '\n';
}

// Hex floats are not read back by operator>> everywhere: strtod reads them.
double ReadDouble(std::istream& in) {
  std::string word;
  if (!(in >> word)) throw std::runtime_error("ends early");
  char* end = nullptr;
  const double value = std::strtod(word.c_str(), &end);
  if (end == word.c_str() || *end != '\0') throw std::runtime_error("'" + word + "' is no number");
  return value;
}

core::FilterState ReadState(std::istream& in) {
  core::FilterState state;
  int support = 0, dimension = 0;
  std::size_t features = 0;
  if (!(in >> state.has_robot >> support >> dimension >> features) || dimension < 0 ||
      dimension > 100000 || features > 100000) {
    throw std::runtime_error("bad filter header");
  }
  state.support = static_cast<core::Foot>(support);
  for (std::size_t i = 0; i < features; ++i) {
    core::FeatureSlot slot;
    int kind = 0;
    if (!(in >> slot.id >> kind >> slot.offset >> slot.dimension >> slot.still)) {
      throw std::runtime_error("bad feature");
    }
    slot.kind = static_cast<core::FeatureKind>(kind);
    state.features.push_back(slot);
  }
  state.mean.resize(dimension);
  for (int i = 0; i < dimension; ++i) state.mean[i] = ReadDouble(in);
  state.covariance.resize(dimension, dimension);
  for (int i = 0; i < dimension; ++i) {
    for (int j = 0; j < dimension; ++j) state.covariance(i, j) = ReadDouble(in);
  }
  return state;
}

}  // namespace

void WriteCheckpoint(const std::string& path, const RunSettings& settings,
                     const EstimatorCheckpoint& checkpoint) {
  std::ostringstream out;
  out << CheckpointHeader(kMagic, settings) << checkpoint.instant << '\n'
      << std::hexfloat << checkpoint.next_control.x << ' ' << checkpoint.next_control.y << ' '
      << checkpoint.next_control.theta << std::defaultfloat << '\n';
  WriteState(out, checkpoint.localization);
  out << (checkpoint.tracker ? 1 : 0) << '\n';
  if (checkpoint.tracker) WriteState(out, *checkpoint.tracker);
  WriteFileAtomically(path, out.str());
}

std::optional<EstimatorCheckpoint> ReadCheckpoint(const std::string& path,
                                                  const RunSettings& settings) {
  std::ifstream file(path);
  if (!file) return std::nullopt;
  try {
    ReadCheckpointHeader(file, kMagic, settings);
    EstimatorCheckpoint checkpoint;
    int has_tracker = 0;
    if (!(file >> checkpoint.instant)) throw std::runtime_error("no instant");
    checkpoint.next_control = {ReadDouble(file), ReadDouble(file), ReadDouble(file)};
    checkpoint.localization = ReadState(file);
    if (!(file >> has_tracker)) throw std::runtime_error("ends early");
    if (has_tracker) checkpoint.tracker = ReadState(file);
    return checkpoint;
  } catch (const std::exception& error) {
    throw std::runtime_error("checkpoint " + path + ": " + error.what());
  }
}

}  // namespace viewplan::services
