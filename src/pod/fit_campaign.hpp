#pragma once
// `michi fit` as a library call: the precise orbits of several consecutive daily SP3 files,
// cut into daily arcs (24 h, or 30 h = 3 + 24 + 3 h across the day boundaries), each GPS and
// QZSS satellite fitted with the configured dynamic model.
#include <functional>
#include <string>
#include <vector>

#include "io/sp3.hpp"
#include "pod/dynamics.hpp"
#include "pod/network_eop.hpp"
#include "pod/orbit_fit.hpp"

namespace michi::pod {

struct FitRequest {
  std::vector<io::Sp3Data> files;    // consecutive days, any order (sorted by first epoch)
  std::vector<std::string> sats;     // empty: every GPS and QZSS satellite of the files
  std::string srp;                   // empty: dynamics.srp of the configuration
  double arc_h = 24.0;               // 24 or 30
  std::string onlyDay;               // "2019-098": fit only the arc of that day, the other files
                                     // serve as its neighbours (a campaign's per-day job)
  OrbitFitOptions fit;
  // The frame of the SP3 files' own Earth orientation (fit.estimate_eop, michi fit
  // --estimate-eop): corrections to the a priori pole, its rates and LOD, common to every satellite
  // of an arc, estimated with their orbits. An analysis centre's orbits are in the ITRF of its
  // own estimated EOP, which differ from the IERS series by 0.05-0.2 mas (7-25 mm at GPS
  // altitude): a pole offset turns with the Earth in inertial space, which no orbit follows, so
  // fitting with the IERS series leaves it in the residuals (docs/gps-force-model.md).
  bool estimateEop = false;
};

struct ArcFit {
  int day = 0;                       // index of the file the arc is centred on
  std::string dayLabel;              // "2019-097"
  const io::Sp3Data* centre = nullptr;  // the file of that day (in the request)
  time::Epoch start, end;
  std::vector<OrbitFitResult> satellites;
  EopCorrection eop;                 // estimated (FitRequest::estimateEop) pole and rates
  int eopPasses = 0;                 // fits of the whole arc that estimated them
  int eopSatellites = 0;             // satellites that determined them (fits within 5 x the median)
};

// progress(done, total, what) is called after each satellite.
using FitProgress = std::function<void(std::size_t done, std::size_t total, const std::string&)>;

std::vector<ArcFit> fitDays(const FitRequest& request, const DynamicsFactory& dynamics,
                            const force::EnvironmentProvider& environment,
                            const FitProgress& progress = {});

// The fitted orbits of one arc as SP3 (ITRF positions and velocities) at the epochs of the
// centre file, satellites that were fitted only; in the frame of the arc's estimated EOP when
// there are.
io::Sp3Data fittedSp3(const ArcFit& arc, const io::Sp3Data& centre,
                      const force::EnvironmentProvider& environment);

}  // namespace michi::pod
