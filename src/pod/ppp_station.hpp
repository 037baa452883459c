#pragma once
// One station's observations ready for an undifferenced IF estimator: read, preprocessed,
// its satellites set up (attitude law, antenna), its candidates and epochs, its geometry (tides,
// loading, ARP, a priori ZHD) and its initial state. Shared by PPP (one station, fixed
// satellites) and the network POD (every station, estimated satellites), so that both model the
// observations with exactly the same code. Not a public API.
#include <Eigen/Core>

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "attitude/satellite_catalogue.hpp"
#include "io/antex.hpp"
#include "io/blq.hpp"
#include "io/rinex_obs.hpp"
#include "io/sinex.hpp"
#include "obs/observable_biases.hpp"
#include "obs/preprocessing.hpp"
#include "pod/ppp.hpp"
#include "pod/ppp_model.hpp"

namespace michi::pod::detail {

// The read-only tables every station looks itself up in (read once for a network).
struct StationTables {
  const io::AntennaCatalogue& antennas;
  const attitude::SatelliteCatalogue& catalogue;
  const io::SinexData* sinex = nullptr;  // a priori positions (nullptr: RINEX header)
  std::string sinexName;                 // for the warnings
  const std::map<std::string, io::OceanLoadingCoefficients>* blq = nullptr;
  std::string blqName;
  const obs::ObservableBiases* biases = nullptr;  // satellite OSBs to apply (PPP-AR), or none
  // For a station the SINEX lacks (none: the RINEX header, warned): its a priori position, or
  // nullopt for the header; throws to leave the station out (pod/station_apriori.hpp).
  std::function<std::optional<Eigen::Vector3d>(const std::filesystem::path&, const io::RinexObsData&,
                                               const struct Reporter&)> notInSinex;
};

// Progress messages and warnings (logged and kept in the station's result).
struct Reporter {
  const PppProgress& progress;
  PppResult& res;
  void say(const std::string& s) const;
  void warn(const std::string& w) const;
};

// The satellites met in a station's observations, set up on first use (attitude law, antenna);
// those the source has no orbit or clock for are remembered and skipped.
class SatelliteRegistry {
 public:
  SatelliteRegistry(const SatelliteSource& source, const StationTables& tables,
                    const time::Epoch& firstObs, const Reporter& rep)
      : source_(source), tables_(tables), firstObs_(firstObs), rep_(rep) {}
  std::optional<std::size_t> of(const std::string& prn);
  std::vector<Satellite>& satellites() { return sats_; }
  const std::set<std::string>& withoutProducts() const { return noProducts_; }

 private:
  void setAntenna(Satellite& s) const;
  const SatelliteSource& source_;
  const StationTables& tables_;
  time::Epoch firstObs_;
  const Reporter& rep_;
  std::vector<Satellite> sats_;
  std::map<std::string, std::size_t> satIndex_;
  std::set<std::string> noProducts_;
};

// A station after reading (phase 1) and after its geometry is set (phase 2).
struct PreparedStation {
  std::string name;                      // RINEX MARKER NAME (4-character code first)
  io::RinexObsHeader header;
  const io::Antenna* rcvAnt = nullptr;   // nullptr: zero receiver PCO/PCV (warned)
  Eigen::Vector3d apriori = Eigen::Vector3d::Zero();
  std::optional<io::OceanLoadingCoefficients> blq;
  std::vector<Satellite> sats;
  std::vector<Candidate> cand;           // sorted by epoch
  std::vector<EpochGeometry> epochs;
  std::map<int, obs::ArcSummary> arcs;   // the preprocessing's arcs by id (MW means: wide-lane)
  std::set<int> integerArcs;             // arcs with every OSB applied (StationTables::biases)
  std::map<std::string, std::string> floatSatellites;  // satellites without OSBs, and why
  // Phase 2.
  Eigen::Vector3d arpOffset = Eigen::Vector3d::Zero();  // ARP - marker, ITRS
  double zhd = 0.0;
  std::unique_ptr<ParameterBins> bins;
  State state;
};

// Phase 1: reads and preprocesses the RINEX file, finds the receiver antenna, the a priori
// position (aprioriOverride, else the SINEX, else the header) and the ocean loading, sets up
// the satellites of `source` and the candidates in the window of opt. Writes station,
// receiverAntenna, apriori, preprocessing, skippedSatellites and warnings into rep.res.
// Throws Error when nothing is usable (no dual-frequency observation, no products, no position).
PreparedStation readStation(const std::filesystem::path& observations, const PppOptions& opt,
                            const time::TimeScales& scales, const SatelliteSource& source,
                            const StationTables& tables, const Reporter& rep,
                            const std::optional<Eigen::Vector3d>& aprioriOverride = std::nullopt);
// The same for one station's consecutive files (a 30 h arc from three daily files), read as
// one (pod/arc_inputs.hpp mergeObservations); messages name the first file.
PreparedStation readStation(const std::vector<std::filesystem::path>& files, const PppOptions& opt,
                            const time::TimeScales& scales, const SatelliteSource& source,
                            const StationTables& tables, const Reporter& rep,
                            const std::optional<Eigen::Vector3d>& aprioriOverride = std::nullopt);

// Applies the satellite OSBs to the preprocessed observations (obs/observable_biases.hpp) and
// records the integer arcs and the float satellites in st; a file that does not cover the
// observations is not applied (warned: all ambiguities float).
void applyBiases(const obs::ObservableBiases& biases, obs::PreprocessingResult& pre, PreparedStation& st,
                 const Reporter& rep);

// Phase 2: the environment and displacements per epoch, ARP offset, ZHD, parameter bins and
// the initial state.
void setGeometry(const force::EnvironmentProvider& env, const PppOptions& opt,
                 PreparedStation& st);

// The fixed inputs of the observation model of a prepared station.
ModelContext modelContext(const PppOptions& opt, const SatelliteSource& source,
                          const force::EnvironmentProvider& env, const PreparedStation& st);

// Residuals, rejection counts and the RMS statistics (all, per system, per satellite, per
// elevation band) of a station's final solution into res.
void stationStatistics(const PppOptions& opt, const std::vector<Satellite>& sats,
                       const std::vector<Candidate>& cand, const std::vector<EpochGeometry>& epochs,
                       PppResult& res);

}  // namespace michi::pod::detail
