#include "time/tabulated_series.hpp"

#include <erfa.h>
#include <erfam.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cmath>
#include <thread>
#include <vector>

namespace michi::time {

namespace {
const Epoch kStart = Epoch::fromTaiSeconds(646272000, 0.0);  // 2020-06-25 (any epoch will do)
}

// A sinusoid of the shortest sub-daily EOP period (11.97 h) at the 30 min step: the error is
// within the bound of the header, 1.07e-3 (w h)^8 A, and nodes are reproduced exactly.
TEST(TabulatedSeries, SinusoidWithinTheLagrangeBound) {
  const double w = 2.0 * M_PI / (11.97 * 3600.0), h = 1800.0;
  std::atomic<int> calls{0};
  const TabulatedSeries<2> t(kStart, kStart + 86400.0, h, [&](const Epoch& e) {
    ++calls;
    const double x = w * (e - kStart);
    return std::array<double, 2>{std::sin(x), std::cos(x)};
  });
  EXPECT_EQ(calls.load(), 0);  // lazy: nothing until asked
  double worst = 0.0;
  for (int i = 0; i <= 86400; i += 7) {
    const auto v = t.at(kStart + static_cast<double>(i) + 0.25);
    const double x = w * (i + 0.25);
    worst = std::max({worst, std::abs(v[0] - std::sin(x)), std::abs(v[1] - std::cos(x))});
  }
  const double bound = 1.07e-3 * std::pow(w * h, 8);
  EXPECT_LT(worst, bound);
  EXPECT_GT(worst, 0.01 * bound);  // the bound is not loose by orders of magnitude
  EXPECT_NEAR(t.at(kStart + 3600.0)[0], std::sin(w * 3600.0), 1e-15);
  EXPECT_NO_THROW(t.at(kStart + 86400.0));
  EXPECT_THROW(t.at(kStart - 1e-3), OutOfSpanError);
  EXPECT_THROW(t.at(kStart + 86400.001), OutOfSpanError);
}

// Many threads on a cold table: every node computed once, identical answers.
TEST(TabulatedSeries, ThreadsFillEachBlockOnce) {
  std::atomic<int> calls{0};
  const TabulatedSeries<1> t(kStart, kStart + 10 * 86400.0, 600.0, [&](const Epoch& e) {
    ++calls;
    return std::array<double, 1>{std::cos(1e-4 * (e - kStart))};
  }, 16);
  std::vector<double> out(4, 0.0);
  std::vector<std::thread> th;
  for (int k = 0; k < 4; ++k)
    th.emplace_back([&, k] {
      double s = 0;
      for (int i = 0; i < 20000; ++i) s += t.at(kStart + 43.0 * i)[0];
      out[k] = s;
    });
  for (auto& x : th) x.join();
  for (int k = 1; k < 4; ++k) EXPECT_EQ(out[k], out[0]);
  EXPECT_LE(calls.load(), static_cast<int>(10 * 86400 / 600 + 8 + 16));
}

// TDB - TT (eraDtdb at the geocentre, ~800 terms, shortest periods of days) at the 1 h step of
// force::EnvironmentProvider, over a year: interpolation error below 1e-15 s.
TEST(TabulatedSeries, TdbMinusTtAtTheStepOfTheEnvironment) {
  auto dtdb = [](const Epoch& e) {
    const double days = (static_cast<double>(e.taiWhole()) + e.taiFrac() + 32.184) / 86400.0;
    return std::array<double, 1>{eraDtdb(ERFA_DJ00, days, 0.0, 0.0, 0.0, 0.0)};
  };
  const TabulatedSeries<1> t(kStart, kStart + 365.0 * 86400.0, 3600.0, dtdb);
  double worst = 0.0;
  for (int i = 0; i < 19990; ++i) {
    const Epoch e = kStart + 1577.123 * i;
    worst = std::max(worst, std::abs(t.at(e)[0] - dtdb(e)[0]));
  }
  std::printf("TDB-TT tabulated at 1 h: worst %.2e s\n", worst);
  EXPECT_LT(worst, 1e-15);
}

}  // namespace michi::time
