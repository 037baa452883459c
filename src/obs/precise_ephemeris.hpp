#pragma once
// Precise orbits and clocks for PPP: satellite positions interpolated from SP3 files and
// satellite clocks from RINEX clock files (or the SP3 clocks when no clock file is given).
//
// Orbits: the SP3 positions (ITRS, the SP3 frame, centre of mass) of one or several files
// are merged per satellite (consecutive days: the midnight epoch written in both is kept once,
// the first file's value; generally, epochs of a later file up to the last epoch already read
// are skipped); samples flagged as manoeuvre ('M', SP3-c columns 75-80) or absent
// (0.000000) are dropped. position() is a Lagrange polynomial of order `orbitOrder` (default
// 10: 11 points, centred on t where the data allows; the IGS practice for 15 min orbits, and
// far below 1 mm for 5 min ones). Refused (false): t more than one interval before the first
// or after the last sample of the satellite, and any window that would span a gap (a spacing
// above 1.5 intervals, e.g. a dropped manoeuvre sample): t must lie in a run of regularly
// spaced samples holding at least orbitOrder + 1 of them.
//
// Clocks: the satellite clock offset in seconds as in the product (no relativistic correction
// applied: the observation model adds -2 r.v/c^2). From the clock files when they hold the
// satellite, else from the SP3 clocks (option sp3ClockFallback); linear between the two
// neighbouring samples; none across a spacing of more than maxClockGapIntervals intervals (the
// satellite's own most frequent spacing in the clock files, e.g. 30 s or 300 s; the SP3
// interval for SP3 clocks), none beyond the first or last sample, and none across a clock
// event flag ('E' in SP3) at either neighbour (the value at the flagged sample itself is given).
#include <Eigen/Core>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "io/rinex_clock.hpp"
#include "io/sp3.hpp"
#include "time/epoch.hpp"
#include "time/time_scales.hpp"

namespace michi::obs {

struct PreciseEphemerisOptions {
  int orbitOrder = 10;              // Lagrange polynomial order (points = order + 1)
  double maxClockGapIntervals = 2;  // linear clock interpolation refused beyond this spacing
  bool sp3ClockFallback = true;     // SP3 clocks for satellites absent from the clock files
};

class PreciseEphemeris {
 public:
  // Reads the files (SP3 in any order: they are sorted by first epoch; clock files likewise).
  // Throws InputError for bad files, Error for SP3 files of different intervals.
  PreciseEphemeris(const std::vector<std::filesystem::path>& sp3Files,
                   const std::vector<std::filesystem::path>& clockFiles,
                   const time::TimeScales& scales, PreciseEphemerisOptions options = {});
  // From data already read (tests, or a caller that reads the files itself).
  PreciseEphemeris(std::vector<io::Sp3Data> sp3, std::vector<io::RinexClockData> clocks,
                   PreciseEphemerisOptions options = {});

  // ITRS position (m) of sat ("G01") at t, and its velocity (m/s, the derivative of the same
  // polynomial, in the rotating frame) when asked; false when refused (see above).
  bool position(const std::string& sat, const time::Epoch& t, Eigen::Vector3d& itrs_m,
                Eigen::Vector3d* velocity = nullptr) const;
  // position() of several satellites at t, written to r (resized; nullopt where refused).
  void positions(const time::Epoch& t, const std::vector<std::string>& sats,
                 std::vector<std::optional<Eigen::Vector3d>>& r) const;
  // Satellite clock offset (s) at t; nullopt when refused or unknown.
  std::optional<double> clock(const std::string& sat, const time::Epoch& t) const;

  bool hasOrbit(const std::string& sat) const;
  bool hasClock(const std::string& sat) const;
  // "clk", "sp3" or "" (none): where clock(sat, t) comes from.
  std::string clockSource(const std::string& sat) const;
  // Satellites with both a usable orbit and a clock, sorted.
  std::vector<std::string> satellites() const;
  // Satellites listed in a file header (SP3 or clock PRN LIST) without a usable orbit, or
  // without a clock from either source: to report, since PPP drops them.
  std::vector<std::string> satellitesWithoutOrbit() const;
  std::vector<std::string> satellitesWithoutClock() const;

  double orbitInterval_s() const { return orbitInterval_; }
  double clockInterval_s() const { return clockInterval_; }
  std::size_t droppedManoeuvreSamples() const { return droppedManoeuvre_; }
  std::size_t duplicateEpochs() const { return duplicates_; }  // merged midnight epochs

 private:
  struct OrbitSample {
    time::Epoch t;
    Eigen::Vector3d r;
  };
  struct ClockPoint {
    time::Epoch t;
    double bias_s;
    bool event;
  };
  void build(std::vector<io::Sp3Data> sp3, std::vector<io::RinexClockData> clocks);
  std::optional<double> interpolateClock(const std::vector<ClockPoint>& v, double interval,
                                         const time::Epoch& t) const;

  PreciseEphemerisOptions options_;
  double orbitInterval_ = 0.0;
  double clockInterval_ = 0.0;     // clock files
  double sp3ClockInterval_ = 0.0;  // = orbitInterval_
  std::map<std::string, std::vector<OrbitSample>> orbits_;
  std::map<std::string, std::vector<ClockPoint>> clkClocks_;
  std::map<std::string, std::vector<ClockPoint>> sp3Clocks_;
  // Nominal spacing of each satellite's clock-file samples (the most frequent one): files mix
  // 30 s and 300 s satellites, and the gap rule is per satellite.
  std::map<std::string, double> clkIntervals_;
  std::vector<std::string> listed_;  // every satellite named by a header
  std::size_t droppedManoeuvre_ = 0;
  std::size_t duplicates_ = 0;
};

}  // namespace michi::obs
