#pragma once
// The network POD (`michi pod`): orbits and clocks of GPS (+QZSS) satellites, station
// coordinates and troposphere from the undifferenced ionosphere-free code and phase of a
// station network over one arc (paper Table 5), as MADOCA does for an analysis centre.
//
// A run is a list of named steps on one state (GROOPS' processing steps, architecture G3):
//   inputs -> a priori orbits -> preprocessing (per station, in parallel) -> iterations
//   (propagation, observation model, normal equations, solution, screening) -> products.
// Each step is logged with its wall time and counts (PodResult::steps).
//
// Parameters (one family per parametrization, architecture G4; pod/network_normals.hpp):
//  - per satellite: initial state (6) at the middle of the arc, the estimated force-model
//    parameters (ECOM/ECOM2, empirical accelerations; constraints pod.parameter_sigmas);
//  - per station: coordinates (datum: minimum constraints NNT+NNR on the stations with SINEX
//    coordinates, or those stations fixed tightly; the others loose), ZWD piecewise linear,
//    N/E gradients, GPS-QZSS code ISB, a float IF ambiguity per arc;
//  - per epoch, pre-eliminated (model-reference 5.7): receiver clocks and satellite clocks, with
//    a clock datum per connected part of the network (zero mean of the satellite clock
//    corrections, i.e. the mean of the a priori clocks is kept).
#include <Eigen/Core>

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "force/environment.hpp"
#include "io/sp3.hpp"
#include "io/rinex_clock.hpp"
#include "pod/dynamics.hpp"
#include "pod/network_eop.hpp"
#include "pod/ppp.hpp"
#include "pod/spp.hpp"

namespace michi::pod {

// Integer ambiguity resolution (pod.ambiguities and pod.ar_*; pod/ambiguity_resolution.hpp).
struct AmbiguityOptions {
  std::string mode = "float";        // "float" or "fixed"
  double minArc_s = 1800.0;          // arcs shorter than this stay float
  double wlMaxFraction = 0.25;       // |MW - bias - integer| that fixes a wide-lane (cycles)
  double wlMaxSigma_cycles = 0.15;   // sigma of the arc's MW mean that fixes it
  double ratio = 3.0;                // LAMBDA ratio test
  double successRate = 0.999;        // bootstrapped success rate of the fixed set
  double nlMaxScatter_cycles = 0.2;  // no narrow-lane fixed when the corrected floats scatter more
  int rounds = 2;                    // resolution rounds, each on the fixed solution before
  double laterRoundsMaxScatter_cycles = 0.13;  // later rounds only below this float scatter
  // The empirical scatter that calibrates the search's covariance: one "network" figure, or
  // per arc from its time and satellite ("time_satellite", ambiguity_resolution.cpp).
  std::string scatterCalibration = "network";
  double constraintSigma_m = 1.0e-4; // the integers as constraints in the normal equations
  std::string truth;                 // michi simulate's truth/ambiguities.json: wrong fixes
};

struct PodOptions {
  PppOptions station;             // interval, mask, sigmas, troposphere, screening, systems
  double arc_h = 24.0;            // arc length: 24, or 30 = 3+24+3 h with the neighbour days'
                                  // RINEX (pod/arc_inputs.hpp); products stay 24 h
  std::string srpGps = "ecom2", srpQzss = "ecom2";
  std::vector<std::string> parameterSigmas;  // "PATTERN=SIGMA" (pod/parameter_selection.hpp)
  std::string forceApriori = "model";  // constraints pull to: "model" values or the a priori "fit"
  // A long arc (pod.long_arc_h, pod.long_arc_sigma_m): the dynamics start this long before
  // the arc, where the a priori positions (a previous day's product) are pseudo-observations
  // with this sigma per coordinate; 0 h: none.
  double longArc_h = 0.0;
  double longArcSigma_m = 0.02;
  bool estimateEop = true;        // pole, pole rates, LOD (pod/network_eop.hpp)
  // The pole held continuous with the previous day's solution at 00:00 with this sigma (mas;
  // 0: off; pod.eop_continuity_sigma_mas), where PodInputs::previousEop is given; the run sets
  // eopJoin from it.
  double eopContinuitySigma_mas = 0.0;
  std::optional<EopJoin> eopJoin;
  std::string datum = "nnr";      // "nnr", "nnt+nnr" (minimum constraints) or "fiducial"
  double datumSigma_m = 0.001;    // NNT/NNR condition, or each fiducial coordinate
  double looseSigma_m = 10.0;     // other coordinates
  // Stations the SINEX lacks: "spp", "header" or "leave_out" (pod/station_apriori.hpp); the SPP
  // with the "spp" section's options at the POD's interval.
  std::string stationsNotInSinex = "spp";
  SppOptions spp;
  double convergence_m = 0.002;   // largest orbit / station correction that ends the iterations
  int maxIterations = 6;
  // A screening round that rejects at most this fraction of the observations (and splits no
  // arc) is the last: one more solution without them, no further round (pod.screening_last_fraction).
  double screeningLastFraction = 1e-4;
  double minSatelliteHours = 6.0; // satellites observed over a shorter span are left out
  int threads = 2;
  std::string centre = "MIC";     // 3-character analysis centre of the IGS long names
  std::string project = "OPS";    // 3 characters: OPS, MGX, ...
  std::string solution = "FIN";   // FIN, RAP, ...
  bool stepCache = true;          // save / reuse step results under OUT/steps (pod/step_cache.hpp)
  AmbiguityOptions ambiguity;
  // From the "pod" section (and "ppp" defaults for the station model).
  static PodOptions fromConfig(const Config& root);
};

struct PodInputs {
  std::string day;                                   // "2016-044"
  std::vector<std::filesystem::path> observations;   // RINEX files (any mix of stations)
  std::vector<std::filesystem::path> apriori;        // SP3 (a previous day's product or a
                                                     // perturbed truth) or RINEX navigation
  std::vector<std::filesystem::path> aprioriFallback;  // the same kinds, for the satellites
                                                       // that apriori lacks (campaigns)
  std::vector<std::filesystem::path> navigation;     // RINEX navigation files for the SPP a
                                                     // priori of stations the SINEX lacks
  std::vector<std::filesystem::path> antennas;       // ANTEX / NGS, searched in order
  std::filesystem::path sinex;                       // station coordinates (optional)
  std::filesystem::path blq;                         // ocean loading (optional)
  std::vector<std::string> satellites;               // empty: every GPS (+QZSS) satellite
  std::filesystem::path out;                         // products go to out/products
  std::filesystem::path configFile;                  // the user configuration (step keys)
  std::optional<EopCorrection> previousEop;          // the previous day's EOP solution (its
                                                     // pod.json), for pod.eop_continuity_sigma_mas
};

struct PodStep {
  std::string name;
  double seconds = 0.0;
  bool cached = false;               // restored from OUT/steps (inputs unchanged)
  std::map<std::string, double> counts;
};

struct PodSatelliteResult {
  std::string prn, block;
  bool used = false;
  std::string skip;
  std::size_t observations = 0;      // phase observations used
  double phaseRms_m = 0.0, codeRms_m = 0.0;
  double aprioriFitRms_m = 0.0;      // fit of the a priori orbit to its source
  double x0Correction_m = 0.0;       // |estimated - a priori| initial position
  double x0Sigma_m = 0.0;            // formal 3D sigma of the initial position (sigma0 scaled)
  std::size_t longArcSamples = 0;    // a priori positions before the day on the long arc
  double longArcRms_m = 0.0;         // 3D RMS of the orbit against them
  std::map<std::string, double> forceParameters;  // estimated values
};

struct PodStationResult {
  PppResult station;                 // per-station statistics, position, ZTD, warnings
  bool used = false;
  bool fiducial = false;
  std::string skip;
};

struct PodIteration {
  int number = 0;
  double sigma0 = 0.0;
  double maxOrbitCorrection_m = 0.0, maxStationCorrection_m = 0.0;
  std::size_t rejected = 0;          // screening rejections of this round
  std::size_t parameters = 0, observations = 0;
  // Wall time of this solution's parts: orbits propagated + observations modelled at the
  // linearisation it starts from, the normal equations formed (epoch-wise pre-elimination),
  // and the reduced system solved (CHOLMOD, back-substitution, covariance where asked).
  double model_s = 0.0, normals_s = 0.0, solve_s = 0.0;
};

// Fixing rates over the arcs longer than pod.ar_min_arc_s (and, with a truth, wrong fixes).
struct PodAmbiguityReport {
  std::string mode = "float";
  std::size_t arcs = 0;                  // phase arcs >= min arc
  std::size_t wideLaneFixed = 0, narrowLaneFixed = 0;
  std::size_t constraints = 0;           // independent integer constraints (between-satellite)
  std::size_t stationsFixed = 0;         // station-system groups with >= 1 narrow-lane fixed
  // Against the simulation truth (-1: no truth given): fixed integers that differ from the
  // truth beyond the datum (one integer per satellite and per station-system).
  long wideLaneWrong = -1, narrowLaneWrong = -1, truthArcs = -1;
  std::map<std::string, double> wideLaneBias_cycles, narrowLaneBias_cycles;  // per satellite
  double narrowLaneScatter_cycles = 0.0;  // robust scatter of the corrected floats about integers
  // The same of the arcs whose midpoint is in the middle 24 h of the arc (a 30 h arc's 3 h
  // extensions left out: their orbits are the weakest, whatever the network).
  double narrowLaneCoreScatter_cycles = 0.0;
  double seconds = 0.0;
  int rounds = 0;                         // resolution rounds whose fixing stands (pod.ar_rounds)
};

struct PodResult {
  std::string day;
  time::Epoch start, end;            // the arc's first and last epoch
  double arc_h = 24.0;               // the arc the observation files covered (pod/arc_inputs.hpp)
  double longArc_h = 0.0, longArcSigma_m = 0.0;  // the long arc before it (PodOptions)
  std::vector<PodStep> steps;
  std::vector<PodIteration> iterations;
  std::vector<PodStationResult> stations;
  std::vector<PodSatelliteResult> satellites;
  std::vector<std::string> warnings;
  std::size_t observations = 0, parameters = 0, epochParameters = 0;
  std::size_t arcSplits = 0;         // arcs split at a phase step by the screening
  double sigma0 = 0.0;
  double phaseRms_m = 0.0, codeRms_m = 0.0;
  io::Sp3Data orbits;                // the product of the day (24 h), ITRF, 5 min
  io::Sp3Data arcOrbits;             // the whole arc (= orbits for a 24 h arc), for overlaps
  io::RinexClockData clocks;         // satellites and stations
  EopCorrection eop;                 // estimated corrections to the a priori EOP
  std::optional<EopJoin> eopJoin;    // the continuity condition applied, if any
  std::filesystem::path erpFile;
  std::filesystem::path sp3File, clockFile, sinexFile, jsonFile;
  std::filesystem::path biasFile;   // satellite OSBs (pod.ambiguities: fixed), else empty
  std::filesystem::path arcSp3File;  // products/arc/: the whole arc when longer than the day
  double peakRss_MB = 0.0;
  PodAmbiguityReport ambiguity;
};

using PodProgress = std::function<void(const std::string& line)>;

PodResult runPod(const PodInputs& inputs, const PodOptions& options, const Config& config,
                 const std::filesystem::path& dataDir, const force::EnvironmentProvider& env,
                 const PodProgress& progress = {});

}  // namespace michi::pod
