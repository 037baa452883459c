// splitArcsAtPhaseSteps (pod/ppp_solve.hpp): an undetected cycle slip leaves a step of the IF
// phase residuals within an arc; the arc is split there, a clean arc is left alone.
#include <gtest/gtest.h>

#include <random>

#include "pod/ppp_solve.hpp"

namespace michi::pod::detail {

namespace {

// Two satellites, 60 epochs, 1 cm white residuals; satellite 0 (arc 3) gets `step` from epoch
// `at` on: the IF step of a (9, 7) slip is 1.72 m (2.546 * 9 l1 - 1.546 * 7 l2).
std::vector<Candidate> candidates(double step, std::size_t at) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<Candidate> c;
  for (std::size_t e = 0; e < 60; ++e)
    for (std::size_t s = 0; s < 2; ++s) {
      Candidate x;
      x.epoch = e;
      x.sat = s;
      x.arc = s == 0 ? 3 : 5;
      x.modelled = true;
      x.lPhase = noise(rng) + (s == 0 && e >= at ? step : 0.0);
      c.push_back(x);
    }
  return c;
}

}  // namespace

TEST(ArcSplit, UndetectedSlipSplitsTheArcAtTheStep) {
  auto cand = candidates(1.72, 37);
  State st;
  st.ambiguity_m = {{3, 10.0}, {5, -4.0}};
  std::map<int, obs::ArcSummary> arcs{{3, {}}, {5, {}}};
  EXPECT_EQ(splitArcsAtPhaseSteps(cand, st, &arcs), 1u);
  for (const auto& c : cand) {
    if (c.sat == 1) EXPECT_EQ(c.arc, 5);
    else EXPECT_EQ(c.arc, c.epoch >= 37 ? 6 : 3) << c.epoch;
  }
  EXPECT_NEAR(st.ambiguity_m.at(6) - st.ambiguity_m.at(3), 1.72, 0.02);
  EXPECT_EQ(arcs.count(3), 0u);  // its MW mean mixes both sides: float
  EXPECT_EQ(arcs.count(5), 1u);
  // Split once, the residuals corrected: nothing more to split.
  for (auto& c : cand)
    if (c.arc == 6) c.lPhase -= 1.72;
  EXPECT_EQ(splitArcsAtPhaseSteps(cand, st, &arcs), 0u);
}

TEST(ArcSplit, CleanArcsAndSmallStepsStay) {
  auto clean = candidates(0.0, 0);
  State st;
  EXPECT_EQ(splitArcsAtPhaseSteps(clean, st, nullptr), 0u);
  auto small = candidates(0.05, 30);  // 5 cm: 5 sigma of the noise but under minStep_m
  EXPECT_EQ(splitArcsAtPhaseSteps(small, st, nullptr), 0u);
  auto outlier = candidates(0.0, 0);  // one outlier of 1.72 m, two epochs before the arc's end
  for (auto& c : outlier)
    if (c.sat == 0 && c.epoch == 57) c.lPhase += 1.72;
  EXPECT_EQ(splitArcsAtPhaseSteps(outlier, st, nullptr), 0u);
  auto late = candidates(1.72, 56);  // a slip four epochs before the end: split
  EXPECT_EQ(splitArcsAtPhaseSteps(late, st, nullptr), 1u);
}

}  // namespace michi::pod::detail
