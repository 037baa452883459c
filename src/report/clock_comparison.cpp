#include "report/clock_comparison.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace michi::report {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// d[epoch][sat] = A - B at the epochs both products give.
using Differences = std::map<time::Epoch, std::map<std::string, double>>;

Differences differences(const ClockSource& a, const ClockSource& b, const std::string& systems) {
  Differences d;
  for (const auto& [sat, pa] : a.satellites) {
    if (systems.find(sat[0]) == std::string::npos) continue;
    const auto ib = b.satellites.find(sat);
    if (ib == b.satellites.end()) continue;
    std::map<time::Epoch, double> bv;
    for (const auto& p : ib->second) bv[p.time] = p.bias_s;
    for (const auto& p : pa)
      if (const auto it = bv.find(p.time); it != bv.end()) d[p.time][sat] = p.bias_s - it->second;
  }
  return d;
}

// Per satellite: offset and RMS of d minus the epoch means over the satellites not excluded.
void statistics(const Differences& d, std::map<std::string, SatelliteClockComparison>& sats) {
  std::map<std::string, std::vector<double>> res;
  for (const auto& [t, row] : d) {
    double s = 0;
    int n = 0;
    for (const auto& [sat, v] : row)
      if (!sats[sat].excluded) { s += v; ++n; }
    if (n == 0) continue;
    for (const auto& [sat, v] : row) res[sat].push_back(v - s / n);
  }
  for (auto& [sat, c] : sats) {
    const auto& r = res[sat];
    c.epochs = r.size();
    double m = 0;
    for (double x : r) m += x;
    c.offset_s = r.empty() ? 0.0 : m / static_cast<double>(r.size());
    double ss = 0;
    for (double x : r) ss += (x - c.offset_s) * (x - c.offset_s);
    c.rms_s = r.empty() ? 0.0 : std::sqrt(ss / static_cast<double>(r.size()));
  }
}

}  // namespace

ClockComparison compareClocks(const ClockSource& a, const ClockSource& b,
                              const ClockComparisonOptions& options) {
  const Differences d = differences(a, b, options.systems);
  if (d.empty()) throw Error("clock comparison: no satellite epoch common to " + a.name + " and " + b.name);
  std::map<std::string, SatelliteClockComparison> sats;
  for (const auto& [t, row] : d)
    for (const auto& [sat, v] : row) sats[sat].sat = sat;
  for (int pass = 0; pass < 2; ++pass) {
    statistics(d, sats);
    std::vector<double> rms;
    for (const auto& [s, c] : sats)
      if (c.epochs >= options.minEpochs) rms.push_back(c.rms_s);
    const double med = median(rms);
    for (auto& [s, c] : sats) {
      c.excluded = false;
      c.flag.clear();
      if (c.epochs < options.minEpochs) {
        c.excluded = true;
        c.flag = "few epochs";
      } else if (options.outlierFactor > 0 && c.rms_s > options.outlierFactor * med) {
        c.excluded = true;
        c.flag = "outlier";
      }
    }
  }
  ClockComparison out;
  out.epochs = d.size();
  std::vector<double> rms;
  for (auto& [s, c] : sats) {
    if (!c.excluded) rms.push_back(c.rms_s);
    out.satellites.push_back(c);
  }
  out.medianRms_s = median(rms);
  return out;
}

}  // namespace michi::report
