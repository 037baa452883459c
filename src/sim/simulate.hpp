#pragma once
// michi simulate: a GNSS network observation simulator whose truth no michi dynamics made
// (issue 10). Truth orbits are the real SP3 files, Lagrange-interpolated (obs/precise_ephemeris);
// truth satellite clocks the real SP3/CLK clocks interpolated to the observation epochs (then
// linear between those samples: the values written to truth/ ARE the truth), or a seeded clock
// process where a satellite has none.
//
// Observation equation per station, satellite and carrier f (the model PPP inverts,
// pod/ppp_model.cpp, with the same signs and the same obs/ helper functions), metres:
//   P_f = rho_f + c dt_r - c (dt^s + dt_rel) + T + shapiro + I_f + d_r,P - d^s_P + e_P
//   L_f = rho_f + c dt_r,phase - c (dt^s + dt_rel) + T + shapiro - I_f
//         + lambda_f (N + b_r,f - b^s_f + windup) + e_L
// rho_f: the light time solved in GCRS (obs::solveLightTimeGcrs, satellite centre of mass, the
// receiver ARP at the true reception time t_obs - dt_r), then the distance from the carrier's
// satellite phase centre (CoM + R_body PCO_f) to the receiver ARP, plus the carrier's satellite
// PCV, receiver PCO (-PCO_f . e) and receiver PCV (ANTEX/NGS, per carrier: their IF combination is
// the IF correction PPP applies). dt_rel = -2 r.v / c^2. T = m_h ZHD + m_w ZWD + m_g (G_N cos A +
// G_E sin A) (GMF, Saastamoinen ZHD with the GPT pressure of the epoch, random-walk ZWD, constant
// gradients). I_f = 40.3 STEC / f^2 (first order, code delayed, phase advanced) from a
// single-layer VTEC cos(local time) model with the obliquity factor. Station at r_SINEX +
// solid tide + pole tide + ocean loading (obs::stationDisplacement). dt_r: random walk; ms jumps
// (steered receiver) in the code clock only. Code biases d: receiver per code type; satellite
// per code type with a zero IF bias on the clock's pair (GPS C1W/C2W, QZSS C1C/C2L: the IGS
// clocks are IF clocks of those codes), C1C - C1W for GPS. White noise sigma/sin(e).
#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "force/environment.hpp"
#include "time/epoch.hpp"
#include "time/time_scales.hpp"

namespace michi::sim {

struct SimulationOptions {
  time::Epoch start;                 // first epoch (GPST), the day's 00:00 by default
  double span_s = 86400.0;
  double interval_s = 30.0;
  std::uint64_t seed = 1;
  double elevationMask_deg = 5.0;
  double codeSigma_m = 0.3;          // per carrier at zenith, sigma(e) = sigma / sin e
  double phaseSigma_m = 0.003;
  double zwdRandomWalk_m_per_sqrt_s = 0.005 / 60.0;  // 5 mm / sqrt(h)
  double vtecPeak_tecu = 20.0;
  double receiverClockRandomWalk_s_per_sqrt_s = 1e-10;
  int slipsPerStation = 0;
  double outlierRate = 0.0;          // share of the code observations made gross outliers
  int clockJumpsPerStation = 0;
  int gapsPerStation = 0;
  double gapLength_s = 600.0;
  double aprioriPositionSigma_m = 0.5;  // RINEX APPROX POSITION XYZ = truth + this noise
  std::string systems = "GJ";
  bool gzip = false;
  int threads = 2;
  std::string centre = "SIM";        // RUN BY and the a priori SP3 agency

  // From the "simulate" section of the configuration (start from the caller).
  static SimulationOptions fromConfig(const Config& root);
};

struct SimulationInputs {
  std::vector<std::filesystem::path> truthSp3, truthClk;  // clocks: optional
  std::filesystem::path stations;                         // SINEX
  std::vector<std::string> sites;                         // empty: all (or maxStations)
  int maxStations = 0;                                    // 0: no limit
  std::vector<std::filesystem::path> blq;                 // searched in order
  std::vector<std::filesystem::path> antennas;            // ANTEX / NGS, searched in order
  std::filesystem::path satelliteCatalogue;               // empty: the default
  std::filesystem::path out;
};

struct SimulatedStation {
  std::string code, longName;        // "ABPO", "ABPO00XXX"
  std::filesystem::path file;        // DIR/obs/...
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  std::string antenna, antennaModel;  // type + radome; "exact", "radome NONE", "absent (no PCV)"
  std::string oceanLoading;          // the BLQ file used, or "none"
  std::size_t epochs = 0, observations = 0;
  std::size_t slips = 0, outliers = 0, clockJumps = 0, gaps = 0;
};

struct SimulationSummary {
  std::vector<SimulatedStation> stations;
  std::vector<std::string> satellites;            // simulated (orbit + clock)
  std::vector<std::string> satellitesModelClock;  // clock from the seeded process
  std::vector<std::string> satellitesSkipped;     // no orbit / no attitude law
  std::vector<std::string> antennasWithoutPcv;    // receiver antenna types not in the files
  std::vector<std::string> warnings;
  std::vector<std::filesystem::path> files;       // everything written
  double seconds = 0.0;
};

using SimulationProgress = std::function<void(const std::string&)>;
using EnvironmentFactory = std::function<std::shared_ptr<const force::EnvironmentProvider>(
    const time::Epoch& start, const time::Epoch& end)>;

// Runs the simulation and writes DIR/obs, DIR/truth, DIR/apriori. Throws InputError for bad
// files, Error for unusable input (no station, no satellite).
SimulationSummary simulate(const SimulationInputs& inputs, const SimulationOptions& options,
                           const time::TimeScales& scales, const EnvironmentFactory& environment,
                           const SimulationProgress& progress = {});

}  // namespace michi::sim
