#pragma once
// The products of the network POD from its final state (IGS long names; architecture: products
// flow one way, io writes them): SP3-d orbits in the ITRF of the estimated EOP, RINEX clock
// 3.04 of satellites and stations, SINEX 2.02 station coordinates with their covariance. Not a
// public API.
#include <Eigen/Core>

#include <string>
#include <vector>

#include "force/environment.hpp"
#include "io/rinex_clock.hpp"
#include "io/sinex_writer.hpp"
#include "io/sp3.hpp"
#include "pod/network_normals.hpp"
#include "pod/network_orbits.hpp"
#include "pod/network_pod.hpp"

namespace michi::pod::detail {

// The IGS long product name: CCCVPPPTTT_YYYYDDD0000_01D_SMP_CNT.FMT (IGS guidelines).
std::string productName(const PodOptions& o, int year, int doy, const std::string& smp,
                        const std::string& content, const std::string& fmt);

// The orbit product: ITRF positions and velocities of the used satellites at the network epochs
// in [from, to), with the estimated clocks (999999.999999 where not estimated).
io::Sp3Data orbitProduct(const PodOptions& opt, const NetworkOrbits& orbits,
                         const force::EnvironmentProvider& env, const PodResult& res,
                         const time::Epoch& from, const time::Epoch& to);

// The clock product: AS records of the satellites and AR records of the stations at the network
// epochs in [from, to) where they were estimated.
io::RinexClockData clockProduct(const PodOptions& opt, const NetworkOrbits& orbits,
                                const std::vector<NetworkStation>& stations,
                                const time::Epoch& from, const time::Epoch& to);

// The station coordinates: estimate, a priori (with the sigma of its constraint), the joint
// covariance (rows NetworkStation::covarianceRow) of the last solution.
io::SinexSolutionOut sinexProduct(const PodOptions& opt, const std::vector<NetworkStation>& stations,
                                  const Eigen::MatrixXd& cov, const PodResult& res,
                                  const time::Epoch& created);

}  // namespace michi::pod::detail
