#include "pod/ambiguity_resolution.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace michi::pod::detail {

namespace {
double fraction(double x) { return x - std::round(x); }
}  // namespace

// x = N + rec_r - sat_s + noise with known fractional biases: the estimated biases reproduce
// them up to the one common constant (the datum), and x - rec + sat is an integer again, also
// with 3 % of the values off by 0.5 cycle (outliers left out after the first rounds).
TEST(FractionalBiases, RecoversReceiverAndSatelliteBiases) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::uniform_int_distribution<int> n(-50, 50);
  std::normal_distribution<double> noise(0.0, 0.03);
  const std::size_t R = 12, S = 20;
  std::vector<double> rec(R), sat(S);
  for (auto& v : rec) v = u(rng);
  for (auto& v : sat) v = u(rng);
  std::vector<std::tuple<std::size_t, std::size_t, double, double>> x;
  for (std::size_t r = 0; r < R; ++r)
    for (std::size_t s = 0; s < S; ++s) {
      if ((r + s) % 3 == 0) continue;  // not every pair observed
      double v = n(rng) + rec[r] - sat[s] + noise(rng);
      if (x.size() % 33 == 0) v += 0.5;
      x.emplace_back(r, s, v, 1.0);
    }
  const FractionalBiases b = fractionalBiases(x, R, S);
  const double c = fraction(b.receiver[0] - rec[0]);
  for (std::size_t r = 0; r < R; ++r) EXPECT_NEAR(fraction(b.receiver[r] - rec[r] - c), 0.0, 0.03) << r;
  for (std::size_t s = 0; s < S; ++s) EXPECT_NEAR(fraction(b.satellite[s] - sat[s] - c), 0.0, 0.03) << s;
  std::size_t near = 0;
  for (const auto& [r, s, v, w] : x) near += std::abs(fraction(v - b.receiver[r] + b.satellite[s])) < 0.15;
  EXPECT_GT(near, x.size() * 95 / 100);
}

}  // namespace michi::pod::detail
