#pragma once
// Satellite clock comparison of two products A and B (the IGS clock combination's first step,
// Kouba & Springer 2001): at the epochs both give, d_ij = clk_A - clk_B of satellite i at epoch
// j; the clock datum of each product is arbitrary per epoch, so the mean over the satellites of
// epoch j (those not flagged) is removed; each satellite's own constant offset (its code-bias
// datum) is then removed, and its RMS is the standard deviation of what is left. Satellites
// whose RMS exceeds outlierFactor x the median are flagged and left out of the epoch means
// (iterated once). Summary: the median of the satellites' RMS.
#include <map>
#include <string>
#include <vector>

#include "report/clock_fit.hpp"

namespace michi::report {

struct ClockComparisonOptions {
  std::string systems = "GJ";
  double outlierFactor = 5.0;
  std::size_t minEpochs = 10;
};

struct SatelliteClockComparison {
  std::string sat;
  std::size_t epochs = 0;
  double offset_s = 0.0;  // mean of (A - B - epoch mean)
  double rms_s = 0.0;     // RMS after the offset
  bool excluded = false;
  std::string flag;
};

struct ClockComparison {
  std::size_t epochs = 0;
  std::vector<SatelliteClockComparison> satellites;
  double medianRms_s = 0.0;
};

// Throws Error when the products have no common satellite epoch.
ClockComparison compareClocks(const ClockSource& a, const ClockSource& b,
                              const ClockComparisonOptions& options = {});

}  // namespace michi::report
