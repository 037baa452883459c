#pragma once
// The a priori orbits of a simulated day (issue 10: "an SP3 that is the truth perturbed per
// satellite by at least 1 m and 1 mm/s"): per satellite a seeded initial-state error at the
// start of the day, propagated with the Clohessy-Wiltshire (Hill) solution of the linearised
// relative motion about a circular orbit (Clohessy & Wiltshire 1960, J. Aerospace Sci. 27:653;
// Vallado, Fundamentals of Astrodynamics, 4th ed., eq. 6-66), in the radial / along-track /
// cross-track frame of the truth: a smooth, orbit-like error, not white noise. Radial 1-2 m,
// a velocity of 1-1.3 mm/s in the radial/cross-track plane, the along-track velocity nearly
// energy-matched (-2 n x0, bounded) plus up to 2e-5 m/s, which makes the along-track error grow
// by up to ~5 m a day on top of the once-per-revolution terms (up to ~35 m along-track).
#include <Eigen/Core>

#include <string>

#include "io/sp3.hpp"
#include "sim/random.hpp"

namespace michi::sim {

struct InitialStateError {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();    // R, T, N at t0
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();  // R, T, N at t0
};

// Seeded error of one satellite (Random stream "apriori <prn>").
InitialStateError initialStateError(std::uint64_t seed, const std::string& prn, double meanMotion_radps);

// The RTN error dt seconds after t0 (CW solution), metres.
Eigen::Vector3d cwPositionError(const InitialStateError& e, double meanMotion_radps, double dt_s);

// A copy of a truth SP3 whose positions are perturbed (t0 = start, RTN from the truth position
// and the velocity of the neighbouring samples); velocities are dropped. The header's agency is
// set to `agency`, a comment line says what the file is.
io::Sp3Data perturbSp3(const io::Sp3Data& truth, const time::Epoch& start, std::uint64_t seed,
                       const std::string& agency);

}  // namespace michi::sim
