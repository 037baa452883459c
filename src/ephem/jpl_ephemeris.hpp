#pragma once
// Positions and velocities of the Sun, Moon and planets from a JPL DE binary file, by evaluating
// its Chebyshev series (JPL testeph.f / Standish 1998, JPL IOM 312.F-98-048).
//
// Results are geocentric, in the ICRF axes (the DE frame, the GCRS axes up to relativistic
// scaling), SI units, at a TDB instant. The file holds km and km/day: planets and the Sun relative
// to the solar-system barycentre, the Earth-Moon barycentre (EMB), and the Moon relative to the
// Earth, so Earth = EMB - Moon / (1 + EMRAT).
//
// Thread-safe: evaluation is const and keeps no cache; the record is found by arithmetic on the
// uniform record step (checked when reading), which is cheaper than a cached search.
#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string_view>

#include "ephem/body.hpp"
#include "io/jpl_de.hpp"
#include "time/epoch.hpp"
#include "time/time_scales.hpp"

namespace michi::ephem {

struct BodyState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // m/s
};

struct SunMoon {
  Eigen::Vector3d sun;   // geocentric, m
  Eigen::Vector3d moon;  // geocentric, m
};

class JplEphemeris {
 public:
  // Throws InputError if a series the bodies need is missing.
  explicit JplEphemeris(io::JplDeData data);
  static JplEphemeris fromFile(const std::filesystem::path& path);

  // Geocentric position (m) / state (m, m/s) at TDB Julian date jd1 + jd2 (any split; best
  // jd1 = 0h of a day, jd2 = fraction). Earth gives zero. Throws OutOfSpanError outside the file.
  Eigen::Vector3d position(Body body, double jd1, double jd2 = 0.0) const;
  BodyState state(Body body, double jd1, double jd2 = 0.0) const;
  // The same at an epoch, converted to TDB by ts.
  Eigen::Vector3d position(Body body, const time::Epoch& e, const time::TimeScales& ts) const;
  BodyState state(Body body, const time::Epoch& e, const time::TimeScales& ts) const;
  // Geocentric Sun and Moon together (the usual third bodies), sharing the Moon series.
  SunMoon sunAndMoon(double jd1, double jd2 = 0.0) const;
  // Geocentric Sun and Moon states and Venus and Jupiter positions at one date (what
  // force::Environment holds): 6 series evaluations instead of the 10 of two state() and two
  // position() calls, the same numbers bit for bit.
  struct ThirdBodies {
    BodyState sun, moon;
    Eigen::Vector3d venus, jupiter;
  };
  ThirdBodies thirdBodies(double jd1, double jd2 = 0.0) const;
  // Relative to the solar-system barycentre (Moon and Earth included), as in JPL's testpo files.
  BodyState barycentricState(Body body, double jd1, double jd2 = 0.0) const;

  bool covers(double jd1, double jd2 = 0.0) const;
  double firstJd() const { return data_.header.startJd; }  // TDB
  double lastJd() const { return data_.header.endJd; }
  int denum() const { return data_.header.denum; }
  double auMeters() const { return data_.header.auKm * 1000.0; }
  double emrat() const { return data_.header.emrat; }
  const io::JplDeHeader& header() const { return data_.header; }

  // A constant of the file's header record 2 by name ("AU", "EMRAT", "GMS", "GM1", "CLIGHT",
  // ...), in the file's units (km, AU^3/day^2, ...); nullopt when absent.
  std::optional<double> constant(std::string_view name) const;
  // GM (m^3/s^2) from the file's GM1..GM9/GMB/GMS (AU^3/day^2); Earth and Moon split GMB with
  // EMRAT. nullopt when the file does not carry it.
  std::optional<double> gm(Body body) const;

 private:
  struct Sample {
    Eigen::Vector3d p;  // km
    Eigen::Vector3d v;  // km/day
  };
  struct Where {
    const double* record;  // the data record holding the instant
    double tRecord;        // days since its start
  };
  // Throws OutOfSpanError outside the file.
  Where locate(double jd1, double jd2) const;
  template <bool kVelocity>
  Sample evaluate(io::JplSeries s, const Where& w) const;
  template <bool kVelocity>
  Sample geocentric(Body body, double jd1, double jd2) const;
  [[noreturn]] void outOfSpan(double jd1, double jd2) const;

  // Per-series constants of the evaluation, precomputed so that a call does no division.
  struct SeriesEval {
    std::size_t offset = 0;  // in doubles within a record
    int coefficients = 0;
    int subintervals = 0;
    double subLength = 0.0;     // days
    double invSubLength = 0.0;  // 1/days
  };

  io::JplDeData data_;
  std::array<SeriesEval, io::kJplSeriesCount> eval_{};
  double invStep_ = 0.0;      // 1 / days per record
  double moonToEarth_ = 0.0;  // 1 / (1 + EMRAT)
};

}  // namespace michi::ephem
