#include "force/environment.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "support/real_environment.hpp"

namespace michi::force {

TEST(Environment, RealEpochHasConsistentGeometry) {
  MICHI_REQUIRE_ENVIRONMENT();
  const auto& provider = test::realEnvironment();
  const auto e = test::realTimeScales()->fromCivil({2020, 6, 25, 12, 0, 0.0}, time::TimeScale::GPST);
  const Environment env = provider.at(e);
  EXPECT_LT((env.gcrsToItrs * env.itrsToGcrs - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  EXPECT_NEAR(env.sun.norm() / 1.495978707e11, 1.0165, 1e-3);  // near aphelion
  EXPECT_GT(env.moon.norm(), 3.56e8);
  EXPECT_LT(env.moon.norm(), 4.07e8);
  // Same matrix as a direct EarthRotation (the CIP table is interpolated).
  const frames::EarthRotation direct(e, env.eop);
  EXPECT_LT(frames::rotationAngleBetween(direct.gcrsToItrs(), env.gcrsToItrs), 1e-13);
}

// The fast path (tabulated TDB-TT and sub-daily EOP) against the direct evaluation of every
// series, at 2000 random epochs of a PPP-like span (a day + the 6 h margins, a fresh provider so
// that the tables are filled from the start) and of the tests' 7-year provider. Asserted
// tolerances are those stated in environment.hpp and docs/performance.md; the measured maxima
// are printed.
void expectFastMatchesExact(const EnvironmentProvider& p, const time::Epoch& a, double span_s,
                            unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, span_s);
  double rot = 0, tdb = 0, xp = 0, ut1 = 0, lod = 0, sun = 0, moon = 0;
  for (int i = 0; i < 2000; ++i) {
    const time::Epoch e = a + u(rng);
    const Environment f = p.at(e), x = p.atExact(e);
    rot = std::max(rot, frames::rotationAngleBetween(f.gcrsToItrs, x.gcrsToItrs));
    tdb = std::max(tdb, std::abs(((f.tdb.jd1 - x.tdb.jd1) + (f.tdb.jd2 - x.tdb.jd2)) * 86400.0));
    xp = std::max({xp, std::abs(f.eop.xp_rad - x.eop.xp_rad), std::abs(f.eop.yp_rad - x.eop.yp_rad)});
    ut1 = std::max(ut1, std::abs(f.eop.ut1MinusTai_s - x.eop.ut1MinusTai_s));
    lod = std::max(lod, std::abs(f.eop.lod_s - x.eop.lod_s));
    sun = std::max(sun, (f.sun - x.sun).norm());
    moon = std::max(moon, (f.moon - x.moon).norm());
    EXPECT_EQ(f.tt.jd1, x.tt.jd1);
    EXPECT_EQ(f.tt.jd2, x.tt.jd2);
    EXPECT_DOUBLE_EQ(f.eop.dX_rad, x.eop.dX_rad);
  }
  std::printf("fast vs exact: rotation %.2e rad, TDB %.2e s, pole %.2e rad, UT1 %.2e s, "
              "LOD %.2e s, Sun %.2e m, Moon %.2e m\n", rot, tdb, xp, ut1, lod, sun, moon);
  // 1e-13 rad: the rounding of eraEra00 itself (its day count t ~ 7500 d carries 9e-13 d, i.e.
  // 1.5e-14 rad of ERA per ulp: a UT1 change of 5e-13 s flips it); 1e-12 rad is 2.6e-5 m at
  // GNSS distance.
  EXPECT_LT(rot, 1e-13);
  // Two ulp of the two-part JD fraction (4.8e-12 s each): the interpolation error of TDB - TT
  // itself is < 1e-15 s (TabulatedSeries.TdbMinusTtAtTheStepOfTheEnvironment).
  EXPECT_LT(tdb, 1.2e-11);
  EXPECT_LT(xp, 1e-18);
  EXPECT_LT(ut1, 2e-14);  // ulp of UT1-TAI (37 s) is 7e-15 s
  EXPECT_LT(lod, 1e-13);
  EXPECT_LT(sun, 1e-3);   // 1 ulp of the JD (5e-12 s) moves the Sun by 1.5e-7 m
  EXPECT_LT(moon, 1e-5);
}

TEST(Environment, FastPathMatchesExactEvaluation) {
  MICHI_REQUIRE_ENVIRONMENT();
  const auto& wide = test::realEnvironment();
  const auto day = test::realTimeScales()->fromCivil({2020, 6, 25, 0, 0, 0.0}, time::TimeScale::GPST);
  const EnvironmentProvider p = test::realEnvironmentOver(day, day + 86400.0);
  expectFastMatchesExact(p, day - 6 * 3600.0, 36.0 * 3600.0, 1);
  const auto y = test::realTimeScales()->fromCivil({2019, 1, 1, 0, 0, 0.0}, time::TimeScale::GPST);
  expectFastMatchesExact(wide, y, 7 * 365.0 * 86400.0, 2);
}

// The rotation-only path (PPP's light-time loop) is the rotation of at(), bit for bit.
TEST(Environment, RotationOnlyIsTheRotationOfAt) {
  MICHI_REQUIRE_ENVIRONMENT();
  const auto day = test::realTimeScales()->fromCivil({2020, 6, 25, 0, 0, 0.0}, time::TimeScale::GPST);
  const EnvironmentProvider p = test::realEnvironmentOver(day, day + 86400.0);
  for (int k = 0; k < 500; ++k) {
    const time::Epoch t = day - 3600.0 + 211.37 * k;
    const Eigen::Matrix3d a = p.at(t).itrsToGcrs, b = p.itrsToGcrs(t);
    EXPECT_EQ((a - b).cwiseAbs().maxCoeff(), 0.0) << k;
  }
}

TEST(Environment, FastPathKeepsTheSpanOfTheTables) {
  MICHI_REQUIRE_ENVIRONMENT();
  const auto day = test::realTimeScales()->fromCivil({2020, 6, 25, 0, 0, 0.0}, time::TimeScale::GPST);
  const EnvironmentProvider p = test::realEnvironmentOver(day, day + 86400.0);
  EXPECT_NO_THROW(p.at(day - 6 * 3600.0));
  EXPECT_NO_THROW(p.at(day + 30 * 3600.0));
  EXPECT_THROW(p.at(day - 6 * 3600.0 - 1.0), OutOfSpanError);
  EXPECT_THROW(p.at(day + 30 * 3600.0 + 1.0), OutOfSpanError);
}

// How far a rotation can be carried over a light time (|dt| <= 0.1 s) by the Earth rotation
// alone, for a caller that keeps the matrix of the reception epoch (the network POD):
//  - about the ITRS z axis, R(t+dt) = R(t) R3(-w dt): polar motion does not commute with R3, the
//    error is ~|x_p, y_p| w dt plus the precession-nutation rate (measured up to 1.7e-11 rad,
//    0.44 mm at 26000 km: too much);
//  - about the CIP, Q R3(-(ERA + w dt)) W with Q and W of t: only their rates are left
//    (precession-nutation < 6e-12 rad/s), measured 5.6e-13 rad (0.015 mm at 26000 km).
// Here only to quantify the choice: EnvironmentProvider::at() evaluates the rotation at t+dt.
TEST(Environment, RotationCarriedOverTheLightTime) {
  MICHI_REQUIRE_ENVIRONMENT();
  const auto day = test::realTimeScales()->fromCivil({2020, 6, 25, 0, 0, 0.0}, time::TimeScale::GPST);
  const EnvironmentProvider p = test::realEnvironmentOver(day, day + 86400.0);
  const frames::CelestialPoleTable table(day - 3600.0, day + 90000.0);
  auto r3 = [](double a) {
    Eigen::Matrix3d m;
    m << std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1;
    return m;
  };
  double naive = 0.0, cip = 0.0;
  for (int k = 0; k < 200; ++k) {
    const time::Epoch t = day + 431.7 * k;
    const Environment a = p.at(t);
    const frames::EarthRotation rot(t, a.eop, table);
    const double w = frames::kEarthRotationRate_radps * (1.0 - a.eop.lod_s / 86400.0);
    for (double dt : {-0.1, -0.07, 0.07, 0.1}) {
      const Eigen::Matrix3d exact = p.at(t + dt).itrsToGcrs;
      const Eigen::Matrix3d n = a.itrsToGcrs * r3(-w * dt);
      const Eigen::Matrix3d c = rot.gcrsToCirs().transpose() * r3(-(rot.era_rad() + w * dt)) *
                                rot.tirsToItrs().transpose();
      naive = std::max(naive, frames::rotationAngleBetween(exact, n));
      cip = std::max(cip, frames::rotationAngleBetween(exact, c));
    }
  }
  std::printf("rotation carried over |dt| <= 0.1 s: about ITRS z %.2e rad, about the CIP %.2e rad\n",
              naive, cip);
  EXPECT_LT(naive, 3e-11);
  EXPECT_GT(naive, 1e-12);
  EXPECT_LT(cip, 1e-12);
}

}  // namespace michi::force
