#pragma once
// The step "a priori orbits" of the network POD: the a priori SP3 files (a previous day's
// product, a perturbed truth) or the broadcast orbits of RINEX navigation files, fitted by the
// dynamic model and propagated over the arc per satellite (pod/network_orbits), with the
// positions before the day kept for a long arc (pod.long_arc_h).
#include <filesystem>

#include "core/config.hpp"
#include "force/environment.hpp"
#include "io/antex.hpp"
#include "pod/network_orbits.hpp"
#include "pod/network_pod.hpp"
#include "pod/step_timer.hpp"

namespace michi::pod::detail {

// Fills orbits with every wanted satellite of in.apriori (in.aprioriFallback for the ones it
// lacks); warnings and counts into res and step. Throws where no satellite is usable.
void aprioriOrbits(const PodInputs& in, const PodOptions& opt, const Config& config,
                   const std::filesystem::path& dataDir, const force::EnvironmentProvider& env,
                   const io::AntennaCatalogue& antennas, NetworkOrbits& orbits, PodResult& res,
                   StepTimer& step);

}  // namespace michi::pod::detail
