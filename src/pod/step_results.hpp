#pragma once
// What the cached steps of `michi pod` save and restore (pod/step_cache.hpp), and the inputs
// their keys hash. Not a public API.
//  - "a priori orbits": per satellite the fitted initial state and force parameters (the
//    linearisation point of the first iteration), its force constraints, the a priori clocks;
//    restored without fitting: the dynamics are rebuilt and the orbit propagated once;
//  - "solution": the converged state (satellite initial states, force parameters and clocks;
//    station coordinates, clocks, troposphere, ISB, ambiguities; the screening flags of every
//    observation), the iteration records and the coordinates' covariance. Restored on the
//    preprocessed stations, the iterations are skipped; the final linearisation and the
//    products are computed from it as after the iterations.
// The preprocessing per station is not cached: rebuilding it is a few per cent of a run (the
// 133-station day: 10-18 s of 200-400 s), and its state holds references into the tables.
#include <nlohmann/json.hpp>

#include <vector>

#include "pod/network_normals.hpp"
#include "pod/network_orbits.hpp"
#include "pod/network_pod.hpp"
#include "pod/step_cache.hpp"

namespace michi::pod::detail {

// The inputs of the a priori orbits: the a priori files, the options of the fit and of the
// force model (configuration sections "dynamics", "fit"), the arc, the satellites.
StepKey aprioriKey(const PodInputs& in, const PodOptions& opt);
// The inputs of the solution: the a priori key, the observation files used, the station
// tables (SINEX, BLQ, antennas), the sections "pod" and "ppp".
StepKey solutionKey(const StepKey& apriori, const std::vector<std::filesystem::path>& files,
                    const PodInputs& in);

nlohmann::json saveAprioriOrbits(const NetworkOrbits& orbits, const std::vector<std::string>& warnings);
// Rebuilds the satellites of `saved` (dynamics from factory, arc models as aprioriOrbits makes
// them) and propagates them; appends the saved warnings.
void restoreAprioriOrbits(const nlohmann::json& saved, const DynamicsFactory& factory,
                          const PodOptions& opt, NetworkOrbits& orbits, std::vector<std::string>& warnings);

nlohmann::json saveSolution(const NetworkOrbits& orbits, const std::vector<NetworkStation>& stations,
                            const PodResult& res, const Eigen::MatrixXd& stationCov);
// Sets the saved state on orbits and stations; false (nothing changed) when the saved stations
// or satellites are not those of this run.
bool restoreSolution(const nlohmann::json& saved, NetworkOrbits& orbits, std::vector<NetworkStation>& stations,
                     PodResult& res, Eigen::MatrixXd& stationCov);

}  // namespace michi::pod::detail
