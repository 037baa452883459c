#pragma once
// Orbit comparison (model-reference 6, "Orbit overlaps"; the Bernese ORBCMP / IGS combination
// comparison): two orbit products A and B (sets of SP3 files: two analysis centres for a day,
// or two POD arcs that overlap) are differenced, dr = r_A - r_B, at their common epochs (or at a
// chosen step, both interpolated with the Lagrange polynomial of obs::PreciseEphemeris), and dr
// is rotated into radial / along-track / cross-track of orbit A,
//   e_R = r/|r|, e_C = r x v / |r x v|, e_A = e_C x e_R,
// with the INERTIAL velocity v = v_ITRS + omega x r (omega = 7.292115e-5 rad/s about the ITRS
// z axis; polar motion and LOD change the frame by < 1e-9 rad). SP3 is Earth-fixed: for a GEO
// v_ITRS is ~0 and for the QZSS IGSOs the Earth-fixed "orbit normal" swings by tens of degrees
// over a day, so the Earth-fixed velocity mixes along- and cross-track.
//
// Optionally a 7-parameter Helmert transformation between the products is estimated from all
// satellites not flagged (equal weights, one set for the whole window, the IGS practice for
// comparing centres) and removed before the statistics, in the linearised form of IERS
// Conventions 2010 eq. 4.5 with r the position of A:
//   r_A - r_B = T + D r + R x r,   R = (R1, R2, R3) the rotation angles about x, y, z,
// i.e. the parameters take B onto A.
//
// Statistics: per satellite RMS_k = sqrt(mean((dr.e_k)^2)) for k = R, A, C and the 3D RMS
// sqrt(RMS_R^2 + RMS_A^2 + RMS_C^2); per block (models/satellites.yaml at the middle of the
// window), per system and overall pooled over the epochs of the satellites kept, with the
// median of the satellites' 3D RMS. A satellite whose 3D RMS exceeds outlierFactor times the
// median of its system, or with fewer than minEpochs epochs, is reported but flagged and left
// out of the summaries and of the Helmert estimate (iterated until the flags settle). Samples
// flagged as manoeuvre ('M') or absent in either product are left out (as PreciseEphemeris
// does); in step mode no epoch is interpolated across such a gap.
#include <Eigen/Core>

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "attitude/satellite_catalogue.hpp"
#include "core/config.hpp"
#include "io/sp3.hpp"
#include "time/epoch.hpp"
#include "time/time_scales.hpp"

namespace michi::report {

struct OrbitComparisonOptions {
  double step_s = 0.0;          // 0: the epochs common to both products; > 0: interpolated
  int interpolationOrder = 10;  // Lagrange order (positions in step mode, velocities always)
  bool helmert = false;         // estimate and remove a 7-parameter Helmert transformation
  // Systems whose satellites the Helmert is estimated from (applied to all); none of them
  // compared: from every satellite kept. "G": the frame from GPS alone, the QZSS orbits (the
  // IGSO/GEO ones 10-80 cm off in a weak network) would carry their errors into every satellite.
  std::string helmertSystems = "G";
  double outlierFactor = 5.0;   // 3D RMS > factor x median of the system: flagged (0: off)
  std::size_t minEpochs = 10;   // satellites with fewer common epochs: flagged
  std::string systems = "GJ";   // SP3 system letters compared
  bool inertialVelocity = true; // false: the Earth-fixed velocity (to show its error only)
  std::filesystem::path catalogueFile;  // empty: models/satellites.yaml
  static OrbitComparisonOptions fromConfig(const Config& root);
};

// Mean and RMS of dr in (R, A, C), m.
struct RacStats {
  std::size_t n = 0;
  Eigen::Vector3d mean_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d rms_m = Eigen::Vector3d::Zero();
  double rms3d_m = 0.0;
};

struct SatelliteComparison {
  std::string sat;       // "G05"
  std::string svn;       // "G050"; empty when the catalogue does not know the PRN
  std::string block;     // "GPS-IIR-M"; "unknown" when not in the catalogue
  RacStats stats;        // after the Helmert transformation when estimated
  bool excluded = false; // left out of the summaries and the Helmert estimate
  std::string flag;      // "" or why excluded ("outlier: 3D RMS 5.1 x median", "few epochs")
  std::size_t refused = 0;  // common epochs without a usable velocity / interpolation
};

struct GroupComparison {
  std::size_t satellites = 0;    // kept ones
  RacStats pooled;               // over all epochs of the kept satellites
  double medianRms3d_m = 0.0;    // median of the kept satellites' 3D RMS
};

struct HelmertTransformation {
  bool estimated = false;
  std::size_t points = 0;                                  // positions used
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero(); // T
  Eigen::Vector3d rotation_rad = Eigen::Vector3d::Zero();  // R1, R2, R3
  double scale = 0.0;                                      // D (dimensionless)
  Eigen::Vector3d translationSigma_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d rotationSigma_rad = Eigen::Vector3d::Zero();
  double scaleSigma = 0.0;
  double rmsBefore_m = 0.0, rmsAfter_m = 0.0;  // 3D RMS per position of the points used
};

// One epoch of one satellite (after the Helmert transformation when estimated).
struct OrbitDifference {
  std::string sat;
  time::Epoch t;
  Eigen::Vector3d xyz_m;  // r_A - r_B, ITRS
  Eigen::Vector3d rac_m;  // radial, along, cross
};

struct OrbitComparison {
  time::Epoch start, end;  // the common window
  double step_s = 0.0;     // 0: common epochs
  std::size_t epochs = 0;  // distinct epochs compared
  std::vector<SatelliteComparison> satellites;  // sorted by PRN
  std::map<std::string, GroupComparison> perBlock, perSystem;  // systems: "GPS", "QZSS", ...
  GroupComparison overall;
  HelmertTransformation helmert;
  std::vector<std::string> onlyInA, onlyInB;  // of the systems compared
  std::size_t manoeuvreSamplesA = 0, manoeuvreSamplesB = 0;  // dropped 'M' samples
  std::vector<OrbitDifference> differences;
  std::vector<std::string> warnings;
};

// Reads the SP3 files of one product (strict: a bad line throws InputError naming file + line).
std::vector<io::Sp3Data> readOrbitProduct(const std::vector<std::filesystem::path>& files,
                                          const time::TimeScales& scales);

// Compares product A with product B (each one or several SP3 files, merged as consecutive days).
// Throws Error when the products have no satellite epoch in common.
OrbitComparison compareOrbits(const std::vector<io::Sp3Data>& a, const std::vector<io::Sp3Data>& b,
                              const attitude::SatelliteCatalogue& catalogue,
                              const OrbitComparisonOptions& options = {});

// The system name of an SP3 satellite id: "GPS", "QZSS", "Galileo", ...
std::string systemName(char letter);

// One line per satellite epoch: epoch (GPST ISO), sat, dR dA dC dX dY dZ (m).
void writeOrbitDifferences(const std::filesystem::path& path, const OrbitComparison& comparison,
                           const time::TimeScales& scales);

}  // namespace michi::report
