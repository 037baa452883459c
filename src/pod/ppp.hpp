#pragma once
// Precise point positioning (PPP): the estimation core (estim/sparse_normal_equations) with one
// station and the satellites fixed to precise orbits and clocks (SP3 + RINEX clock). Static (one
// position per run) or kinematic (a position per epoch, pre-eliminated with the clock).
//
// Observations (obs/preprocessing): undifferenced ionosphere-free (IF) code P and phase L per
// epoch and satellite, GPS C1C/C2W + L1C/L2W and QZSS C1C/C2L + L1C/L2L (model-reference 5.1).
// Model (5.2-5.4), every term ADDED to the geometric range rho:
//   P = rho + c dt_r - c (dt^s + dt_rel) + T + shapiro + PCO/PCV_sat + PCO/PCV_rcv [+ ISB_J]
//   L = P-like geometry + lambda_NL * windup + B_arc
// rho from the light-time equation in GCRS (satellite ITRS -> GCRS with the Environment's
// rotation at emission, receiver at reception); dt_rel = -2 r.v/c^2; T = m_h ZHD(Saastamoinen,
// GPT pressure) + m_w ZWD + m_g (G_N cos A + G_E sin A) with GMF; the station at
// r = marker + d_solid + d_ocean + d_pole, the ARP = marker + antenna delta (H/E/N).
// Parameters: station position (3, or per epoch when kinematic), receiver clock per epoch
// (pre-eliminated, 5.7), ZWD piecewise linear between nodes every ztdInterval_s (or piecewise
// constant, ztdModel), N/E gradients piecewise constant
// (gradientInterval_s, loosely constrained), a float IF ambiguity per arc, one GPS-QZSS
// inter-system bias on the code (the QZSS phase offset goes into the QZSS ambiguities).
// Weights: sigma(e) = sigma_zenith / sin(e), i.e. p = sin^2(e) / sigma_zenith^2 (or the
// flatter rtklib-like law, PppOptions::weighting).
// Gauss-Newton iterations until the position changes by < 0.1 mm, then residual screening on the
// converged linearisation: per round, in every epoch, the observation with the largest
// normalised residual |v| sqrt(p) is rejected when it exceeds outlierFactor * sigma0 (and its
// |v| exceeds 3 RMS of its kind), and the system is re-solved; until no rejection.
#include <Eigen/Core>

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "force/environment.hpp"
#include "frames/geodetic.hpp"
#include "time/epoch.hpp"
#include "time/time_scales.hpp"

namespace michi::pod {

// Integer ambiguity resolution of PPP (michi ppp --ar --bia, pod/ppp_ambiguity.hpp): the
// satellite OSBs of a Bias-SINEX file applied, wide-lane from the arc's Melbourne-Wuebbena mean,
// narrow-lane by LAMBDA on the between-satellite differences of the IF ambiguities, the fixed
// integers as conditions in the same normal equations.
struct PppArOptions {
  bool enabled = false;
  double minArc_s = 600.0;           // arcs shorter than this stay float
  double wlMaxFraction = 0.25;       // |MW - receiver bias - integer| that fixes a wide-lane
  double wlMaxSigma_cycles = 0.15;   // sigma of the arc's MW mean that fixes it
  double ratio = 3.0;                // LAMBDA ratio test
  double successRate = 0.999;        // bootstrapped success rate of the fixed subset
  double nlMaxScatter_cycles = 0.2;  // no narrow-lane fixed above this float scatter
  double constraintSigma_m = 1.0e-4; // the integers as conditions in the normal equations
  double ttffStep_s = 300.0;         // time to first fix: growing windows of this step (0: off)
  int ttffMinFixed = 4;              // narrow-lane fixed ambiguities that count as "fixed"
};

struct PppOptions {
  bool kinematic = false;
  double interval_s = 300.0;        // processing interval (the preprocessing decimates to it)
  double elevationMask_deg = 10.0;
  double codeSigma_m = 0.3;         // IF code at zenith
  double phaseSigma_m = 0.003;      // IF phase at zenith
  // Elevation weighting: "sin2" sigma(e) = sigma_z / sin e; "rtklib" sigma^2(e) =
  // sigma_z^2 (1 + 1/sin^2 e) / 2.
  std::string weighting = "sin2";
  double ztdInterval_s = 7200.0;    // ZWD piece length / node spacing
  std::string ztdModel = "linear";    // "constant" per piece, or "linear" between nodes
  double gradientInterval_s = 86400.0;
  double gradientSigma_m = 0.01;    // a priori constraint of each N/E gradient
  int maxIterations = 8;
  double convergence_m = 1e-4;
  double outlierFactor = 4.0;       // normalised residual threshold, in sigma0
  int maxScreeningRounds = 20;
  std::string systems = "GJ";       // systems used
  std::optional<time::Epoch> from, to;  // processing window (GPST)
  // The preprocessing sees only the window (pod/arc_inputs.hpp clipToWindow): a PPP's window is
  // its data (a time-to-first-fix window never uses later data). The network POD preprocesses
  // its files whole (false): an arc crossing the ends of its 30 h window is continuous in the
  // files, and its wide-lane mean is the better for the epochs outside (67 stations at 5 min,
  // 2019-098: 3945 wide-lanes fixed against 3712 clipped); its length for the ambiguity
  // resolution is counted inside the window.
  bool preprocessWindowOnly = true;
  // Preprocessing (obs/preprocessing.hpp) thresholds that matter for PPP.
  double maxGap_s = 600.0;
  int minArcEpochs = 5;
  std::filesystem::path satelliteCatalogue;  // models/satellites.yaml (empty: default path)
  PppArOptions ar;

  // From the "ppp" section of the configuration.
  static PppOptions fromConfig(const Config& root);
};

struct PppInputs {
  std::filesystem::path observations;              // RINEX obs (CRX, .gz)
  std::vector<std::filesystem::path> sp3, clocks;  // clocks may be empty: SP3 clocks
  std::vector<std::filesystem::path> antennas;     // ANTEX / NGS, searched in order
  std::filesystem::path blq;                       // empty: no ocean loading (warned)
  std::filesystem::path sinex;                     // optional a priori (else the RINEX header)
  std::vector<std::filesystem::path> biases;       // Bias-SINEX OSB files (PPP-AR)
};

struct PppStats {
  double phaseRms_m = 0.0, codeRms_m = 0.0;
  std::size_t phaseObservations = 0, codeObservations = 0;
  // The floor of codeRms_m that no observation model can go below: the RMS of the IF
  // code-minus-phase (code residual minus phase residual) with its mean per ambiguity arc
  // removed, over the observations whose code and phase are both used. Ionosphere, geometry,
  // clocks and troposphere cancel in it; what is left is the code's own noise and multipath
  // (the phase's is ~100 times smaller), as in teqc's MP1/MP2 but for the IF code.
  double codeNoise_m = 0.0;
  std::size_t codeNoiseObservations = 0;
};

// Statistics of the observations in one elevation band [low, high).
struct PppElevationBand {
  double low_deg = 0.0, high_deg = 0.0;
  PppStats stats;
};

struct PppResidual {
  time::Epoch epoch;
  std::string sat;
  double elevation_deg = 0.0;
  double code_m = 0.0, phase_m = 0.0;  // O - C after the final solution
  int arc = 0;
  bool codeUsed = true, phaseUsed = true;
  std::string flag;                    // "" or the rejection reason(s)
};

struct PppZtd {
  time::Epoch start, end;    // the piece's span (linear model: the node, start = end)
  double value_m = 0.0;      // total zenith delay at the station: ZHD (mean over the piece) + ZWD
  double wet_m = 0.0;        // estimated ZWD
  double sigma_m = 0.0;
};

struct PppKinematicEpoch {
  time::Epoch epoch;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
};

// The outcome of the integer ambiguity resolution (PppOptions::ar).
struct PppAmbiguityReport {
  bool attempted = false;
  std::size_t ambiguities = 0;       // float ambiguities of the solution (all systems)
  std::size_t integerArcs = 0;       // with every OSB applied, long enough: candidates
  std::size_t wideLaneFixed = 0, narrowLaneFixed = 0;  // narrow-lane: incl. the references
  double fixedFraction = 0.0;        // narrowLaneFixed / ambiguities
  double ratio = 0.0, successRate = 0.0;  // of the fixed set (the smallest over the systems)
  std::map<std::string, double> receiverWideLane_cycles;  // per system
  std::optional<double> timeToFirstFix_s;  // first growing window with ttffMinFixed fixes
  Eigen::Vector3d floatPosition_m = Eigen::Vector3d::Zero();  // the float solution's
  Eigen::Vector3d floatSigmaEnu_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d floatDifferenceEnu_m = Eigen::Vector3d::Zero();
  std::vector<PppKinematicEpoch> floatKinematic;
  double floatPhaseRms_m = 0.0;
  std::map<std::string, std::string> floatSatellites;  // satellite -> why it stays float
  std::map<std::string, double> narrowLaneScatter_cycles;  // per system: robust, about integers
  std::vector<std::string> warnings;                   // why a system was not fixed
};

struct PppResult {
  std::string station;               // RINEX MARKER NAME
  std::string receiverAntenna;       // "ASH701945E_M    SCIS"
  bool kinematic = false;
  time::Epoch first, last;           // epochs processed
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // marker, ITRS (frame of the orbits)
  frames::Geodetic geodetic;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();   // ECEF, sigma0^2 N^-1
  Eigen::Vector3d sigmaEnu_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d apriori_m = Eigen::Vector3d::Zero();
  std::string aprioriSource;         // "rinex header" / "sinex"
  Eigen::Vector3d differenceEnu_m = Eigen::Vector3d::Zero();  // estimate - a priori, E N U
  double phaseRms_m = 0.0, codeRms_m = 0.0, sigma0 = 0.0;
  std::size_t candidates = 0;        // phase observations offered to the estimator
  std::size_t keptPhase = 0, keptCode = 0;
  double keptFraction = 0.0;         // kept phase / candidates (screening rejections only)
  std::map<std::string, PppStats> perSystem;     // "G", "J"
  std::map<std::string, PppStats> perSatellite;  // "G05"
  PppStats overall;                              // all kept observations (incl. the code noise)
  std::vector<PppElevationBand> perElevation;    // 10-degree bands from the mask up
  std::vector<PppZtd> ztd;
  Eigen::Vector2d gradientNE_m = Eigen::Vector2d::Zero();  // first piece
  double isb_m = 0.0;                // GPS-QZSS code bias (0 if no QZSS)
  std::map<std::string, std::size_t> rejected;  // by reason (observations)
  std::map<std::string, std::size_t> preprocessing;  // obs::PreprocessingReport::counts
  // The preprocessing's noise model at zenith per system ("G"): GF prediction residual (m), MW
  // (wide-lane cycles); obs::PreprocessingReport.
  std::map<std::string, double> noiseGfZenith_m, noiseMwZenith_cycles;
  std::vector<std::string> warnings;
  std::vector<std::string> skippedSatellites;   // without orbit/clock products
  std::vector<std::string> antennaFallbacks;    // e.g. "J03: QZS-2 (J002) PCO"
  std::vector<PppResidual> residuals;
  std::vector<PppKinematicEpoch> kinematicPositions;
  PppAmbiguityReport ar;                         // ambiguity resolution (if asked)
  int iterations = 0, screeningRounds = 0;
  std::size_t arcs = 0, epochs = 0, parameters = 0;
  double modelSeconds = 0.0, solveSeconds = 0.0;   // wall time of the modelling / the solves
  std::size_t observationsModelled = 0;            // model evaluations (code+phase pairs)
};

using PppProgress = std::function<void(const std::string& stage)>;

// Builds the Environment provider over [start, end] once the observations are read.
using EnvironmentFactory = std::function<std::shared_ptr<const force::EnvironmentProvider>(
    const time::Epoch& start, const time::Epoch& end)>;

// Runs the PPP. Throws michi::Error for unusable input (no observations, no products for any
// satellite), InputError for bad files.
PppResult runPpp(const PppInputs& inputs, const PppOptions& options,
                 const time::TimeScales& scales, const EnvironmentFactory& environment,
                 const PppProgress& progress = {});
// The same with an environment that already spans the observations (+ a few minutes).
PppResult runPpp(const PppInputs& inputs, const PppOptions& options,
                 const force::EnvironmentProvider& env, const PppProgress& progress = {});

// The residual file: one line per satellite and epoch
// "epoch(GPST ISO) sat elevation_deg code_res_m phase_res_m flag".
void writePppResiduals(const std::filesystem::path& path, const PppResult& result,
                       const time::TimeScales& scales);

}  // namespace michi::pod
