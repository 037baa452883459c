#pragma once
// Single point positioning (SPP) from code observations and broadcast ephemerides (or precise
// orbits and clocks, SppInputs::precise): the a priori
// of the network POD (paper Table 5: non-fiducial stations are constrained loosely to the
// single-point solution), the receiver clock a priori and a screen of the data.
//
// Per epoch, iterative weighted least squares (Gauss-Newton) for the antenna position and one
// receiver clock per system present (the second is the GPS-QZSS inter-system clock offset):
//   P = rho + c dt_r,sys - c dt^s + T [+ I_Klobuchar]
// with
//  - P the ionosphere-free code (alpha P1 + beta P2, obs/gnss_signals.hpp), or, where only L1
//    code exists and the options allow it, the L1 code with the Klobuchar delay I (IS-GPS-200
//    20.3.3.5.2.5) from the nav header's GPSA/GPSB (ION ALPHA/BETA) and dt^s - TGD;
//  - rho from the light-time equation in ECEF with the Sagnac rotation (obs/light_time.hpp) at
//    the reception instant t_obs - dt_r (the epoch is receiver time);
//  - dt^s the broadcast clock with the relativistic term F e sqrtA sin E (IS-GPS-200
//    20.3.3.3.3.1). af0..af2 refer to the IF combination of P1/P2 (20.3.3.3.3.2), so no TGD on
//    the IF code; GPS L1 is taken as C1W (P(Y)) where present, C1C only else: C1C-C1W
//    (P1-C1, a few dm) is not corrected, broadcast messages carry no such bias;
//  - T = m_h(e) ZHD + m_w(e) ZWD, ZHD Saastamoinen with GPT pressure, ZWD Saastamoinen's wet
//    formula with GPT temperature and a fixed relative humidity, GMF mapping;
//  - the receiver antenna phase centre taken at the ARP (receiver PCO/PCV, dm, are not
//    applied); the marker is the ARP minus the RINEX ANTENNA: DELTA H/E/N.
// Weights p = 1/sigma^2, sigma = sigma_z / sin e ("sin2") or sigma^2 = sigma_z^2 (1 + 1/sin^2 e)/2
// ("rtklib"). Screening (RAIM-like): after convergence the largest normalised residual
// w = |v| / sigma_v (sigma_v from the residual covariance Q_vv = P^-1 - A N^-1 A^T, Baarda's
// w-test) above a threshold is excluded and the epoch re-solved, as long as at least
// minSatellites satellites (and one redundant) remain; otherwise the epoch is rejected.
// The static station estimate is the robust mean of the epoch positions (median and MAD clip,
// then the mean of the kept epochs) with its ENU scatter.
#include <Eigen/Core>

#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "frames/geodetic.hpp"
#include "io/rinex_nav.hpp"
#include "io/rinex_obs.hpp"
#include "pod/ppp_model.hpp"
#include "time/epoch.hpp"
#include "time/time_scales.hpp"

namespace michi::pod {

struct SppOptions {
  double interval_s = 30.0;          // epochs at multiples of it in the day; 0 = every epoch
  double elevationMask_deg = 10.0;
  std::string systems = "GJ";
  // "auto": IF code where both codes exist, else L1 + Klobuchar; "if": IF only (single-frequency
  // observations skipped); "klobuchar": L1 code + Klobuchar for every satellite.
  std::string ionosphere = "auto";
  double codeSigma_m = 1.0;          // IF code at zenith, incl. broadcast orbit/clock error
  double singleFrequencySigma_m = 3.0;  // L1 code + Klobuchar at zenith (model error ~50 %)
  std::string weighting = "sin2";    // "sin2" or "rtklib" (as PppOptions::weighting)
  double relativeHumidity = 0.7;     // for the a priori ZWD (RTKLIB's value)
  int maxIterations = 10;
  double convergence_m = 1e-4;       // position correction that ends the iterations
  double outlierThreshold = 4.0;     // w-test threshold of the screening
  int minSatellites = 5;             // never exclude below this many satellites
  double maxPdop = 30.0;             // epochs with a larger PDOP are rejected
  double staticOutlierFactor = 5.0;  // robust mean: reject epochs beyond this many MAD sigmas
  std::optional<time::Epoch> from, to;  // processing window (GPST), to exclusive

  // From the "spp" section of the configuration.
  static SppOptions fromConfig(const Config& root);
};

struct SppInputs {
  std::filesystem::path observations;              // RINEX obs (2/3/4, CRX, .gz)
  std::vector<std::filesystem::path> navigation;   // RINEX nav files (GPS/QZSS LNAV), or
  // precise orbits and clocks instead (SP3 + CLK, or the network POD's a priori orbits for its
  // stations without SINEX coordinates; IF code only: no Klobuchar, no TGD).
  const detail::SatelliteSource* precise = nullptr;
};

// Klobuchar coefficients (IS-GPS-200 20.3.3.5.1.7): alpha in s, s/semicircle^n; beta in s, ...
struct KlobucharCoefficients {
  std::array<double, 4> alpha{}, beta{};
};
// From the RINEX nav header IONOSPHERIC CORR "GPSA"/"GPSB" (RINEX 3/4) or ION ALPHA/ION BETA
// (RINEX 2); nullopt when absent.
std::optional<KlobucharCoefficients> klobucharFromHeader(const io::RinexNavHeader& header);
// L1 ionospheric group delay (m), IS-GPS-200 20.3.3.5.2.5 (Figure 20-4); gpsSecondsOfWeek: GPS
// time of the reception (only its time of day matters).
double klobucharDelayL1(const KlobucharCoefficients& k, const frames::Geodetic& station,
                        double azimuth_rad, double elevation_rad, double gpsSecondsOfWeek);

struct SppSatelliteResidual {
  std::string sat;
  double elevation_deg = 0.0, azimuth_deg = 0.0;
  double residual_m = 0.0;   // O - C at the final solution
  double w = 0.0;            // normalised residual (w-test) at the final solution
  bool used = true;
  bool ionosphereFree = true;  // false: L1 code + Klobuchar
  std::string flag;          // "" or "raim" / "below mask"
};

struct SppEpoch {
  time::Epoch epoch;
  bool solved = false;
  std::string status;        // "ok" or the reason of the rejection
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // marker, ECEF
  double clock_m = 0.0;      // c dt_r of the first system of `systems` present
  double isb_m = 0.0;        // c (dt_r,J - dt_r,G) when both are present
  bool hasIsb = false;
  double pdop = 0.0, sigma0 = 0.0;
  int satellites = 0;        // used in the solution
  int iterations = 0;
  std::vector<std::string> excluded;  // satellites excluded by the screening
  std::vector<SppSatelliteResidual> residuals;
};

struct SppSatelliteStats {
  std::size_t used = 0, excluded = 0;
  double rms_m = 0.0;        // residual RMS of the used observations
};

struct SppResult {
  std::string station;
  time::Epoch first, last;
  std::string ionosphere;                  // the option used
  std::size_t epochsTotal = 0, epochsSolved = 0;
  std::map<std::string, std::size_t> epochsRejected;  // reason -> epochs
  // Satellite observations not used, by reason ("no ephemeris", "below elevation mask",
  // "system not used", "single frequency", "no code", "excluded by screening").
  std::map<std::string, std::size_t> skipped;
  std::vector<std::string> satellitesWithoutEphemeris;  // never had a usable ephemeris
  std::size_t ifObservations = 0, singleFrequencyObservations = 0;  // used
  std::size_t exclusions = 0;              // screening exclusions in solved epochs
  // Static estimate (robust mean of the solved epochs).
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();         // marker
  Eigen::Vector3d antennaPosition_m = Eigen::Vector3d::Zero();  // ARP = marker + delta H/E/N
  frames::Geodetic geodetic;
  Eigen::Vector3d scatterEnu_m = Eigen::Vector3d::Zero();    // std of the epoch positions
  Eigen::Vector3d sigmaMeanEnu_m = Eigen::Vector3d::Zero();  // scatter / sqrt(n) (white noise)
  std::size_t staticEpochs = 0, staticOutliers = 0;
  Eigen::Vector3d apriori_m = Eigen::Vector3d::Zero();        // RINEX header (marker)
  Eigen::Vector3d differenceEnu_m = Eigen::Vector3d::Zero();  // estimate - a priori
  double meanPdop = 0.0, meanSatellites = 0.0, residualRms_m = 0.0;
  double isbMean_m = 0.0;
  std::size_t isbEpochs = 0;
  std::map<std::string, SppSatelliteStats> perSatellite;
  std::vector<SppEpoch> epochs;
  std::vector<std::string> warnings;
  double seconds = 0.0;                    // wall time of the run
};

using SppProgress = std::function<void(const std::string& stage)>;

// Runs the SPP. Throws InputError for bad files (a corrupt nav record: file and line), Error
// for unusable input (no ephemerides, no epoch solved).
SppResult runSpp(const SppInputs& inputs, const SppOptions& options,
                 const time::TimeScales& scales, const SppProgress& progress = {});
// The same on observations already read (inputs.observations names them in messages only);
// options.interval_s selects the epochs at its multiples in the GPS week.
SppResult runSpp(const io::RinexObsData& data, const SppInputs& inputs, const SppOptions& options,
                 const time::TimeScales& scales, const SppProgress& progress = {});

// The per-epoch file: "epoch(GPST) status nsat X Y Z dE dN dU clock_m isb_m pdop excluded".
void writeSppEpochs(const std::filesystem::path& path, const SppResult& result,
                    const time::TimeScales& scales);

}  // namespace michi::pod
