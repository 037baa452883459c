#pragma once
// Orbit overlaps of consecutive 30 h arcs (3 + 24 + 3 h): the fitted orbits of day d and day d+1
// are compared over their common 6 h, 21:00 of day d to 03:00 of day d+1; the RMS of the
// difference in radial, along-track and cross-track (and 3D) is the standard measure of the
// internal consistency of an orbit product (MADOCA, IGS ACs).
#include <string>
#include <vector>

#include "pod/fit_campaign.hpp"

namespace michi::pod {

struct Overlap {
  std::string sat;
  std::string days;  // "2019-097/2019-098"
  std::size_t samples = 0;
  double rms3d_m = 0.0, rmsRadial_m = 0.0, rmsAlong_m = 0.0, rmsCross_m = 0.0;
};

// For every pair of consecutive arcs and every satellite fitted in both, the overlap statistics
// sampled every step_s over the common span of the two arcs. Arcs with estimated EOP
// (ArcFit::eop) are compared in the terrestrial frame of each one's EOP, as the SP3 products
// would be (environment needed then; without it, in the GCRS).
std::vector<Overlap> orbitOverlaps(const std::vector<ArcFit>& arcs, double step_s = 300.0,
                                   const force::EnvironmentProvider* environment = nullptr);

}  // namespace michi::pod
