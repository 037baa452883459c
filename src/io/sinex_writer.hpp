#pragma once
// SINEX 2.02 writer for station coordinate solutions (IERS "SINEX - Solution (Software/technique)
// INdependent EXchange Format", version 2.02): the header line, FILE/REFERENCE, FILE/COMMENT,
// INPUT/ACKNOWLEDGEMENTS, SITE/ID, SITE/RECEIVER, SITE/ANTENNA, SITE/ECCENTRICITY,
// SOLUTION/EPOCHS, SOLUTION/STATISTICS, SOLUTION/ESTIMATE, SOLUTION/APRIORI and
// SOLUTION/MATRIX_ESTIMATE L COVA (lower triangle, three values per line), with the fixed
// columns of the format (section 2 of the 2.02 document; the same columns as IGS's weekly
// igs20P*.snx). readSinex (sinex.hpp) reads the result back.
//
// Units as the reader's: metres; epochs GPST, written "YY:DDD:SSSSS" rounded to the second.
// Empty DOMES numbers, descriptions, serial numbers and firmware are written as dashes over
// their columns, as the format asks of a character field without information.
// The written file is complete or absent (writeFileAtomically).
#include <Eigen/Core>

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "time/epoch.hpp"

namespace michi::io {

// One station: SITE/ID, the site blocks and its X/Y/Z estimate. Empty receiver/antenna types
// or an absent eccentricity leave the station out of that block.
struct SinexStationOut {
  std::string code;         // 4 characters ("WTZR")
  std::string point = "A";  // point code (2 characters)
  std::string domes;        // "14201M010"
  std::string technique = "P";
  std::string description;  // up to 22 characters
  double lon_deg = 0.0, lat_deg = 0.0, height_m = 0.0;  // approximate; east longitude
  // Solution number of the SOLUTION blocks (4 characters, right-aligned) and of the site blocks
  // (IGS combinations write "----" there).
  std::string solution = "1";
  std::string siteSolution = "1";
  // Windows of SITE/RECEIVER, SITE/ANTENNA, SITE/ECCENTRICITY (nullopt: "00:000:00000", open).
  std::optional<time::Epoch> receiverFrom, receiverUntil, antennaFrom, antennaUntil, eccFrom,
      eccUntil;
  std::string receiverType, receiverSerial, receiverFirmware;  // A20, A5, A11
  std::string antennaType;    // A20: the 16-character type and the 4-character radome
  std::string antennaSerial;  // A5
  std::optional<Eigen::Vector3d> eccentricity_m;  // in the order of eccentricityReference
  std::string eccentricityReference = "UNE";
  // SOLUTION/EPOCHS of this station (nullopt: the solution's start, end and their middle).
  std::optional<time::Epoch> dataStart, dataEnd, meanEpoch;
  // Estimate and a priori (m). The estimate's sigmas come from the covariance when one is
  // given, else from positionSigma_m.
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d positionSigma_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d apriori_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d aprioriSigma_m = Eigen::Vector3d::Zero();
  char constraint = '2';  // 0 fixed/tight, 1 significant, 2 unconstrained
  std::optional<time::Epoch> referenceEpoch;  // nullopt: the solution's referenceEpoch
};

struct SinexStatistic {
  std::string name;   // "NUMBER OF OBSERVATIONS", "VARIANCE FACTOR", ... (A30)
  double value = 0.0;
  bool integer = false;  // written as I22, else E22.15
};

struct SinexSolutionOut {
  std::string agency = "MCH";      // A3, creating agency
  std::string dataAgency;          // A3 (blank: the creating agency)
  time::Epoch created, dataStart, dataEnd, referenceEpoch;
  std::string technique = "P";
  char constraint = '2';           // header constraint code of the solution
  std::vector<std::pair<std::string, std::string>> reference;  // FILE/REFERENCE (A18, A60)
  std::vector<std::string> comments;                           // FILE/COMMENT (A79)
  std::vector<std::pair<std::string, std::string>> acknowledgements;  // A3, A75 (optional)
  std::vector<SinexStatistic> statistics;                             // optional
  std::vector<SinexStationOut> stations;
  // 3n x 3n covariance of the estimates (m^2), X Y Z per station in station order; empty: no
  // SOLUTION/MATRIX_ESTIMATE block.
  Eigen::MatrixXd covariance;
  bool writeApriori = true;
};

// The text of the file. Throws michi::Error naming the station and field for a value that does
// not fit its column or a covariance of the wrong size.
std::string formatSinex(const SinexSolutionOut& s);
void writeSinex(const std::filesystem::path& path, const SinexSolutionOut& s);

// "YY:DDD:SSSSS" of a GPST epoch rounded to the second; "00:000:00000" for nullopt.
std::string sinexEpochText(const std::optional<time::Epoch>& t);

}  // namespace michi::io
