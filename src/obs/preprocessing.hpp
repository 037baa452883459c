#pragma once
// GNSS observation preprocessing for an undifferenced ionosphere-free (IF) estimator: receiver
// clock jumps, cycle slips, gaps, outliers, ambiguity arcs, decimation, short arcs.
//
// Order of the steps (all on the file's own sampling, so that slips are seen between close
// epochs; decimation only chooses which epochs are output):
//  1. signal selection (signal_selection.hpp), dual-frequency code and phase required;
//  2. receiver clock jumps: millisecond jumps of the code common to all satellites, not seen
//     in the phase (steered code, free phase), are detected from the epoch differences of
//     code minus phase and repaired by adding the jump to the phases from that epoch on (so
//     phase and code follow the same clock);
//  3. per satellite: a new ambiguity arc at the first epoch, after a gap > maxGap_s, at a
//     loss-of-lock indicator (bit 0) on either phase, when the phase codes change, at a
//     Melbourne-Wuebbena (MW) jump (Blewitt 1990: |MW - running mean| > max(mwMin_cycles,
//     mwSigmaFactor * running sigma), confirmed by the next epoch, else that epoch is an
//     outlier and rejected) and at a geometry-free (GF, L1 - L2 in m) jump
//     (|GF - GF predicted linearly from the two previous epochs| > gfThreshold_m +
//     gfRate_m_per_s * dt);
//  4. decimation to interval_s (epochs at multiples of it in the day);
//  5. arcs with fewer than minArcEpochs output epochs are dropped.
// The elevation mask is not applied here (it needs the geometry: the PPP does it). Given the
// elevations (ElevationFunction), the GF and MW tests of step 3 also scale with the noise of the
// station's own observations at each elevation (noise model below), so that the low,
// noisy observations of a rising or setting satellite do not open arcs at noise.
#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "io/rinex_obs.hpp"
#include "obs/signal_selection.hpp"
#include "time/epoch.hpp"

namespace michi::obs {

struct PreprocessingOptions {
  double interval_s = 300.0;       // output interval; 0 = every epoch of the file
  double maxGap_s = 600.0;         // a gap longer than this starts a new arc
  int minArcEpochs = 5;            // arcs with fewer output epochs are dropped
  // Melbourne-Wuebbena test, wide-lane cycles. The threshold is max(mwMin_cycles,
  // mwSigmaFactor * sigma), sigma the running standard deviation of the arc (at least
  // mwSigmaFloor_cycles), used once the arc has mwMinEpochs epochs (before: mwInitial_cycles).
  double mwMin_cycles = 1.0;
  double mwSigmaFactor = 5.0;
  double mwSigmaFloor_cycles = 0.2;
  int mwMinEpochs = 5;
  double mwInitial_cycles = 2.0;
  // Geometry-free test (m): jump allowed = gfThreshold_m + gfRate_m_per_s * dt. On the ESBC
  // day (30 s, Septentrio) the residual of the linear prediction is below 2.5 cm for 99 % and
  // below 9 cm for all epochs without a slip; a 1-cycle slip on L1 moves GF by 0.19 m, on L2
  // by 0.24 m. Equal slips on both carriers (GF moves by 0.054 m per cycle, MW by n1 - n2 = 0)
  // escape both tests: the known blind spot of MW + GF.
  double gfThreshold_m = 0.10;
  double gfRate_m_per_s = 1.0e-4;
  // Elevation-dependent noise (with elevations): sigma(e) = sigma_z / sin(e), the estimator's
  // sin2 weighting, sigma_z estimated per system from all the station's epochs (1.4826 MAD of
  // the zenith-normalised GF prediction residuals and of the MW epoch differences / sqrt 2,
  // robust against the few slips). The GF allowed jump is then max(gfThreshold_m,
  // gfSigmaFactor sigma_gf(e)) + gfRate_m_per_s dt, the MW threshold the larger of the rule
  // above and mwSigmaFactor sigma_mw(e) sqrt(1 + 1/n) (n: the arc's epochs, the uncertainty
  // of its mean). Neither can be tighter than without elevations.
  double gfSigmaFactor = 5.0;
  double noiseMinElevation_deg = 3.0;  // sin(e) taken at least at this elevation
  std::size_t noiseMinSamples = 30;    // fewer samples of a system: no noise model for it
  bool useLli = true;              // LLI bit 0 on L1 or L2 starts a new arc
  // Receiver clock jumps (ms steps of the code, phase not following).
  bool repairClockJumps = true;
  double clockJumpTolerance_ms = 1.0e-4;  // |jump - integer ms| allowed (1e-4 ms = 30 m)
  double clockJumpFraction = 0.8;   // share of the satellites that must show the jump
};

// One ionosphere-free observation ready for the estimator (code_m, phase_m: IF combination
// alpha X1 + beta X2 of gnss_signals.hpp, in metres; phase includes the clock-jump repair).
struct IfObservation {
  std::size_t epochIndex = 0;      // index in RinexObsData::epochs
  time::Epoch epoch;
  std::string sat;
  double code_m = 0;               // IF code
  double phase_m = 0;              // IF phase (L in m), with its float ambiguity of the arc
  int arc = 0;                     // ambiguity arc id, unique over the result; new at every
                                   // slip, gap, LLI, code change (ids of dropped arcs unused)
  double mw_cycles = 0;            // Melbourne-Wuebbena combination, wide-lane cycles
  double gf_m = 0;                 // geometry-free phase L1 - L2, m
  double p1_m = 0, p2_m = 0;       // the selected codes, m
  double l1_m = 0, l2_m = 0;       // the selected phases, m (clock-jump repaired)
  double f1_Hz = 0, f2_Hz = 0;
  std::string codeP1, codeP2, codeL1, codeL2;
};

// An ambiguity arc in the result.
struct ArcSummary {
  int arc = 0;
  std::string sat;
  time::Epoch first, last;         // first and last output epochs
  time::Epoch start;               // the epoch (file sampling) at which the arc started
  std::size_t epochs = 0;          // output epochs
  std::string startReason;         // "first", "gap", "lli", "mw", "gf", "code change", ...
  // MW over all epochs of the arc at the file's sampling: the mean (weighted by sin^2(e) when
  // the elevations are known, else plain), its standard deviation (from the arc's own
  // scatter), and the plain standard deviation of one epoch.
  double mwMean_cycles = 0;
  double mwMeanSigma_cycles = 0;
  double mwStd_cycles = 0;
  std::size_t mwCount = 0;
};

struct ClockJump {
  std::size_t epochIndex = 0;
  time::Epoch epoch;
  double jump_ms = 0;              // the code jump (integer ms), signed
  std::size_t satellites = 0;      // satellites that showed it
  bool repaired = false;
};

struct PreprocessingReport {
  std::size_t inputObservations = 0;   // satellite-epochs of selected systems
  std::size_t keptObservations = 0;    // IfObservations output
  // Rejections and arc starts by reason: "no dual frequency", "decimated", "short arc",
  // "outlier mw", "new arc gap", "new arc lli", "new arc mw", "new arc gf",
  // "new arc code change", "clock jump repaired", ...
  std::map<std::string, std::size_t> counts;
  std::size_t arcs = 0;                // arcs kept
  // The noise model at zenith per system (with elevations): the GF prediction residual (m)
  // and the MW (wide-lane cycles) of one epoch; absent without elevations or samples.
  std::map<char, double> gfSigmaZenith_m;
  std::map<char, double> mwSigmaZenith_cycles;
};

struct PreprocessingResult {
  std::vector<IfObservation> observations;  // epoch order, then satellite order of the file
  std::vector<ArcSummary> arcs;             // kept arcs, by id
  std::vector<ClockJump> clockJumps;
  PreprocessingReport report;
};

// Elevations (rad) of the satellites sats seen at t from the station, written to elevation_rad
// (resized by the function; NaN where unknown). Called once per epoch, in time order.
using ElevationFunction = std::function<void(const time::Epoch& t, const std::vector<std::string>& sats,
                                             std::vector<double>& elevation_rad)>;
// Satellite ITRS positions (m) of sats at t, written to r (resized; nullopt where none).
using ItrsPositions = std::function<void(const time::Epoch& t, const std::vector<std::string>& sats,
                                         std::vector<std::optional<Eigen::Vector3d>>& r)>;
// The elevations of those positions seen from station (ITRS, m; an a priori to a few metres).
ElevationFunction elevationsFrom(ItrsPositions positions, const Eigen::Vector3d& station);
// The same with the positions of precise orbits (kept by reference: eph must outlive the function).
class PreciseEphemeris;
ElevationFunction elevationsFrom(const PreciseEphemeris& eph, const Eigen::Vector3d& station);

PreprocessingResult preprocess(const io::RinexObsData& data,
                               const PreprocessingOptions& options = {},
                               const SignalSelectionOptions& signals = {},
                               const ElevationFunction& elevation = {});
// The same on already selected signals (epochIndex/epoch taken from them).
PreprocessingResult preprocess(const std::vector<SelectedEpoch>& epochs,
                               const PreprocessingOptions& options = {},
                               const ElevationFunction& elevation = {});

}  // namespace michi::obs
