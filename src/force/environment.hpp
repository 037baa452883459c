#pragma once
// What every force model needs that does not depend on the satellite, at one epoch: the Earth's
// orientation and the positions of the Sun, Moon and planets. Computed once per epoch by an
// EnvironmentProvider and shared by all force models of all satellites at that epoch.
#include <Eigen/Core>
#include <memory>

#include "ephem/jpl_ephemeris.hpp"
#include "frames/earth_rotation.hpp"
#include "frames/eop_series.hpp"
#include "time/epoch.hpp"
#include "time/tabulated_series.hpp"
#include "time/time_scales.hpp"

namespace michi::force {

struct Environment {
  time::Epoch epoch;
  time::JulianDate tt;   // for the tidal arguments (IERS 2010 5.7) and ERFA
  time::JulianDate tdb;  // for the ephemeris
  frames::EopValues eop;
  Eigen::Matrix3d gcrsToItrs = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d itrsToGcrs = Eigen::Matrix3d::Identity();
  // Geocentric GCRS positions (m) and velocities (m/s) of the bodies the forces use.
  Eigen::Vector3d sun = Eigen::Vector3d::Zero(), sunVelocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d moon = Eigen::Vector3d::Zero(), moonVelocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d venus = Eigen::Vector3d::Zero();
  Eigen::Vector3d jupiter = Eigen::Vector3d::Zero();
};

// Builds the Environment at any epoch of an arc. Thread-safe after construction (the tables
// below fill themselves on first use, under std::call_once).
//
// at() is the fast path (1.0 us instead of 15 us: tests/bench/environment_bench.cpp,
// docs/performance.md). It evaluates nothing that is smooth at the scale of minutes more than
// once per table node (time/tabulated_series.hpp, 8-point Lagrange, relative error
// <= 1.07e-3 (w h)^8 for a term of angular frequency w):
//  - TDB - TAI (eraDtdb, ~800 terms, shortest periods of days) every 1 h: < 1e-15 s
//    (TabulatedSeries.TdbMinusTtAtTheStepOfTheEnvironment);
//  - the IERS sub-daily EOP (ocean tides + libration, ~140 sin/cos pairs, periods >= 11.9 h)
//    every 15 min: w h <= 0.131, relative 9e-11: < 1e-18 rad in x_p, y_p, < 1e-14 s in UT1;
//  - the CIP X, Y, s (1 h table, < 1e-17 rad) as before.
// The daily EOP interpolation, ERA, the polar-motion matrix and the JPL Chebyshev series stay
// exact. Measured against atExact() at random epochs (Environment.FastPathMatchesExactEvaluation):
// rotation < 1e-13 rad (the rounding of eraEra00 itself), TDB to 2 ulp of the Julian date,
// Sun and Moon identical.
class EnvironmentProvider {
 public:
  // The CIP table spans [start, end] (with a margin for backward integration and light time),
  // tabulated every cipStep_s (1 h: 3.5e-18 rad interpolation error; 6 h: 3.6e-15 rad).
  EnvironmentProvider(std::shared_ptr<const time::TimeScales> scales,
                      std::shared_ptr<const frames::EopSeries> eop,
                      std::shared_ptr<const ephem::JplEphemeris> ephemeris, const time::Epoch& start,
                      const time::Epoch& end, frames::CipSeries cip = frames::kDefaultCipSeries,
                      double cipStep_s = 3600.0);

  // Throws OutOfSpanError outside [start - 6 h, end + 6 h] (the tables' span).
  Environment at(const time::Epoch& e) const;
  // at(e).itrsToGcrs alone, bit for bit, without TDB and the bodies (the light-time loop of
  // PPP rotates precise ITRS orbits several times per observation).
  Eigen::Matrix3d itrsToGcrs(const time::Epoch& e) const;
  // The same with every series evaluated directly (eraDtdb, the sub-daily EOP terms): the
  // reference that at() is tested against. The CIP still comes from the table.
  Environment atExact(const time::Epoch& e) const;

  const time::TimeScales& timeScales() const { return *scales_; }
  const frames::EopSeries& eop() const { return *eop_; }
  const ephem::JplEphemeris& ephemeris() const { return *ephemeris_; }

 private:
  std::shared_ptr<const time::TimeScales> scales_;
  std::shared_ptr<const frames::EopSeries> eop_;
  std::shared_ptr<const ephem::JplEphemeris> ephemeris_;
  Environment finish(const time::Epoch& e, Environment env) const;

  frames::CelestialPoleTable pole_;
  // Shared: the provider stays copyable (the tables hold std::once_flag).
  std::shared_ptr<const time::TabulatedSeries<1>> tdbMinusTai_;  // TDB - TAI (s)
  std::shared_ptr<const time::TabulatedSeries<4>> subdaily_;     // x_p, y_p (rad), UT1, LOD (s)
};

}  // namespace michi::force
