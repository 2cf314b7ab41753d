#include "viewplan/core/camera_assignment.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace viewplan::core {
namespace {

// Any gains: each task's gain of each non-empty subset drawn from [0, 1).
AssignmentProblem RandomProblem(int cameras, int tasks, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> gain(0.0, 1.0);
  AssignmentProblem problem{cameras, {}};
  for (int t = 0; t < tasks; ++t) {
    std::vector<double> gains(std::size_t{1} << cameras);
    for (std::size_t s = 1; s < gains.size(); ++s) gains[s] = gain(rng);
    problem.gains.push_back(gains);
  }
  return problem;
}

// Gains as information has them, monotone and submodular: each camera sees some of a
// task's 8 weighted features, and the task gains the weight of all that its cameras see.
AssignmentProblem CoverageProblem(int cameras, int tasks, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> weight(0.0, 1.0);
  std::bernoulli_distribution sees(0.4);
  AssignmentProblem problem{cameras, {}};
  for (int t = 0; t < tasks; ++t) {
    std::vector<double> weights(8);
    for (double& w : weights) w = weight(rng);
    std::vector<std::uint32_t> seen(static_cast<std::size_t>(cameras), 0);
    for (std::uint32_t& features : seen) {
      for (int f = 0; f < 8; ++f) features |= sees(rng) ? 1u << f : 0u;
    }
    std::vector<double> gains(std::size_t{1} << cameras, 0.0);
    for (std::size_t s = 1; s < gains.size(); ++s) {
      std::uint32_t covered = 0;
      for (int c = 0; c < cameras; ++c)
        covered |= (s >> c) & 1u ? seen[static_cast<std::size_t>(c)] : 0u;
      for (int f = 0; f < 8; ++f)
        gains[s] += (covered >> f) & 1u ? weights[static_cast<std::size_t>(f)] : 0.0;
    }
    problem.gains.push_back(gains);
  }
  return problem;
}

TEST(CameraAssignment, DynamicProgrammingMatchesEnumerationOnRandomProblems) {
  std::mt19937_64 rng(20);
  for (int trial = 0; trial < 300; ++trial) {
    const int cameras = 1 + trial % 5;
    const int tasks = 1 + (trial / 5) % 4;
    const AssignmentProblem problem = RandomProblem(cameras, tasks, rng);
    const Assignment reference = AssignByEnumeration(problem);
    const Assignment exact = AssignExactly(problem);
    ASSERT_NEAR(exact.gain, reference.gain, 1e-12) << "trial " << trial;
    EXPECT_DOUBLE_EQ(TotalGain(problem, exact.task_of_camera), exact.gain);
    for (const int task : exact.task_of_camera) {
      EXPECT_GE(task, 0);
      EXPECT_LT(task, tasks);
    }
  }
}

TEST(CameraAssignment, GreedyKeepsAtLeastHalfOfSubmodularGainsAndSometimesLoses) {
  std::mt19937_64 rng(4);
  double worst_ratio = 1.0;
  int suboptimal = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const AssignmentProblem problem = CoverageProblem(2 + trial % 4, 2 + trial % 3, rng);
    const double optimum = AssignExactly(problem).gain;
    const double greedy = AssignGreedily(problem).gain;
    ASSERT_LE(greedy, optimum + 1e-12);
    if (optimum > 0.0) worst_ratio = std::min(worst_ratio, greedy / optimum);
    suboptimal += greedy < optimum - 1e-12 ? 1 : 0;
  }
  RecordProperty("greedy_worst_ratio", std::to_string(worst_ratio));
  std::printf("greedy: %d of 300 below the optimum, worst at %.3f of it\n", suboptimal,
              worst_ratio);
  EXPECT_GE(worst_ratio, 0.5);
  EXPECT_GT(suboptimal, 0) << "a greedy that is never worse was not tested";
}

TEST(CameraAssignment, GreedyMissesASecondTaskThatOnlyOneCameraCanServe) {
  // Both cameras serve task 0 alike (the second adds nothing); only camera 0 serves task 1.
  const AssignmentProblem problem{2, {{0.0, 1.0, 1.0, 1.0}, {0.0, 0.9, 0.0, 0.9}}};
  EXPECT_EQ(AssignGreedily(problem).gain, 1.0);  // camera 0 to task 0 first, then nothing left
  const Assignment exact = AssignExactly(problem);
  EXPECT_EQ(exact.task_of_camera, (std::vector<int>{1, 0}));
  EXPECT_DOUBLE_EQ(exact.gain, 1.9);
  EXPECT_EQ(AssignByEnumeration(problem), exact);
}

TEST(CameraAssignment, OfEqualGainsTheCamerasGoToTheEarlierTasks) {
  // Nothing to gain anywhere: every camera stays with task 0 (localization, in S4).
  const AssignmentProblem nothing{3, std::vector<std::vector<double>>(3, std::vector<double>(8))};
  EXPECT_EQ(AssignExactly(nothing).task_of_camera, (std::vector<int>{0, 0, 0}));
  // Camera 1 serves task 0 and task 2 alike: task 0 gets it.
  const AssignmentProblem tie{2,
                              {{0.0, 0.0, 0.5, 0.5}, {0.0, 0.7, 0.0, 0.7}, {0.0, 0.0, 0.5, 0.5}}};
  EXPECT_EQ(AssignExactly(tie).task_of_camera, (std::vector<int>{1, 0}));
}

TEST(CameraAssignment, HysteresisKeepsThePreviousAssignmentUnlessBeatenByTheMargin) {
  const AssignmentProblem problem{2, {{0.0, 1.0, 1.0, 1.0}, {0.0, 0.9, 0.0, 0.9}}};
  const Assignment best = AssignExactly(problem);                   // 1.9
  const std::vector<int> previous = {0, 1};                         // 1.0 + 0.0
  EXPECT_EQ(KeepUnlessBeaten(problem, best, previous, 0.5), best);  // 1.9 > 1.5
  EXPECT_EQ(KeepUnlessBeaten(problem, best, previous, 1.0).task_of_camera, previous);
  EXPECT_EQ(KeepUnlessBeaten(problem, best, {0, 0}, 1.0).gain, 1.0);
  EXPECT_EQ(KeepUnlessBeaten(problem, best, {}, 1.0), best);      // no previous instant
  EXPECT_EQ(KeepUnlessBeaten(problem, best, {0, 2}, 1.0), best);  // a task gone since
}

TEST(CameraAssignment, RefusesProblemsItCannotSolve) {
  EXPECT_THROW(AssignExactly({0, {{0.0}}}), std::invalid_argument);
  EXPECT_THROW(AssignExactly({2, {}}), std::invalid_argument);
  EXPECT_THROW(AssignExactly({2, {{0.0, 1.0, 1.0}}}), std::invalid_argument);
  EXPECT_THROW(AssignExactly({1, {{0.5, 1.0}}}), std::invalid_argument);
  EXPECT_THROW(AssignGreedily({1, {{0.0, std::nan("")}}}), std::invalid_argument);
  EXPECT_THROW(AssignByEnumeration({kMaxAssignedCameras + 1, {{0.0}}}), std::invalid_argument);
}

}  // namespace
}  // namespace viewplan::core
