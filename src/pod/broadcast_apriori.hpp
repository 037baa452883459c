#pragma once
// The broadcast a priori of the network POD (issue 10: "A priori orbits: michi fit to the
// broadcast orbits of the real navigation files of the day"): GPS and QZSS LNAV ephemerides of
// RINEX navigation files (2.xx, 3.0x, 4.0x; io/rinex_nav.hpp) sampled over the arc into an SP3
// (ITRF, GPST) that the SP3 a priori path of pod/network_pod.cpp then fits and propagates.
//
// Per satellite and epoch the healthy ephemeris nearest its Toe among those whose fit interval
// covers the epoch (io::selectEphemeris); epochs without one have no record (the fit uses the
// others). Clocks: af0 + af1 dt + af2 dt^2 (IS-GPS-200 20.3.3.3.3.1) WITHOUT the periodic
// relativistic term F e sqrtA sin E, which is what IGS SP3/CLK clocks are: the observation
// model applies -2 r.v/c^2 itself (model-reference 3.x), for SP3 and broadcast a priori alike.
// af0..af2 refer to the P1/P2 ionosphere-free combination, as IGS clocks do (TGD not applied).
//
// Centre of mass: LNAV positions are of the antenna phase centre (IS-GPS-200 20.3.3.4.3), SP3
// positions of the centre of mass. With an ANTEX catalogue the ionosphere-free satellite PCO
// of its z axis (the body z axis points to the geocentre in nominal yaw attitude) is removed
// along the radial direction: r_com = r_apc + z_pco r / |r|. The x/y offsets (a few cm for
// GPS; yaw-dependent) are left to the estimator, as is the difference between the control
// segment's and the IGS's offsets.
#include <filesystem>
#include <string>
#include <vector>

#include "io/antex.hpp"
#include "io/sp3.hpp"
#include "time/epoch.hpp"
#include "time/time_scales.hpp"

namespace michi::pod {

// True if the file (plain or compressed) is a RINEX navigation file, from its content (the
// "RINEX VERSION / TYPE" line with type N), whatever its name.
bool isNavigationFile(const std::filesystem::path& path);

struct BroadcastSampling {
  time::Epoch from, to;        // both included
  double interval_s = 300.0;
  std::string systems = "GJ";  // satellite systems to keep
  const io::AntennaCatalogue* antennas = nullptr;  // satellite PCO (radial); null: none
};

struct BroadcastApriori {
  io::Sp3Data orbits;                     // ITRF positions (centre of mass) and clocks
  std::size_t ephemerides = 0;            // GPS/QZSS LNAV ephemerides read
  std::size_t unhealthy = 0;              // of those, flagged unhealthy
  std::vector<std::string> withoutPco;    // satellites without an ANTEX PCO (APC kept)
  std::vector<std::string> warnings;      // satellites with epochs lacking an ephemeris
};

// Samples the broadcast orbits and clocks of files over [from, to]. Throws InputError naming
// the files when none has a GPS/QZSS LNAV ephemeris, or when none is valid inside the span
// (a navigation file of another day: the span of its Toe is named).
BroadcastApriori broadcastApriori(const std::vector<std::filesystem::path>& files,
                                  const BroadcastSampling& sampling,
                                  const time::TimeScales& scales);

}  // namespace michi::pod
