#include "obs/preprocessing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "frames/geodetic.hpp"
#include "obs/gnss_signals.hpp"
#include "obs/precise_ephemeris.hpp"

namespace michi::obs {

namespace {

constexpr double kMillisecond_m = kSpeedOfLight * 1e-3;  // a 1 ms clock step in range, m

// Seconds of the GPS day of an epoch (Epoch is TAI since J2000.0 = 2000-01-01T12:00:00 TAI;
// GPST = TAI - 19 s), for decimation to multiples of the interval.
bool atMultipleOf(const time::Epoch& e, double interval) {
  if (interval <= 0) return true;
  const double s = std::fmod(static_cast<double>(e.taiWhole() + 43200 - 19), interval) + e.taiFrac();
  const double r = std::fmod(s, interval);
  return r < 1e-3 || interval - r < 1e-3;
}

double median(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  const double hi = *mid;
  return 0.5 * (hi + *std::max_element(v.begin(), mid));
}

// One satellite observation on its way through the steps.
struct Item {
  std::size_t epochPos = 0;  // index in the selected epochs
  std::size_t satPos = 0;    // index in that epoch's satellites (output order)
  const SelectedObs* obs = nullptr;
  double l1m = 0, l2m = 0;   // phases in metres, clock-jump repaired
  double mw = 0, gf = 0;
  double sinEl = std::numeric_limits<double>::quiet_NaN();  // sin(elevation), floored; NaN: unknown
  int arc = -1;
  bool rejected = false;
};

// The station's noise at zenith per system (PreprocessingOptions, elevation-dependent noise).
struct NoiseModel {
  std::map<char, double> gf_m, mw_cycles;
  static double of(const std::map<char, double>& m, const Item& it) {
    const auto p = m.find(it.obs->sat.front());
    return p == m.end() || !(it.sinEl > 0) ? 0.0 : p->second / it.sinEl;
  }
  double gf(const Item& it) const { return of(gf_m, it); }        // sigma at its elevation, 0: none
  double mw(const Item& it) const { return of(mw_cycles, it); }
};

// b continues a (the same arc unless a slip): close in time, no LLI, the same codes, both with
// an elevation.
bool continues(const Item& a, const Item& b, const std::vector<SelectedEpoch>& epochs,
               const PreprocessingOptions& opt) {
  return epochs[b.epochPos].epoch - epochs[a.epochPos].epoch <= opt.maxGap_s &&
         epochs[b.epochPos].flag == 0 && !((b.obs->lli1 | b.obs->lli2) & 1) &&
         a.obs->codeL1 == b.obs->codeL1 && a.obs->codeL2 == b.obs->codeL2 && a.sinEl > 0 && b.sinEl > 0;
}

// 1.4826 x the median of |x| per system: the standard deviation of Gaussian noise, unmoved by
// the few slips among the samples.
std::map<char, double> robustSigma(const std::map<char, std::vector<double>>& samples, std::size_t minSamples) {
  std::map<char, double> out;
  for (const auto& [sys, v] : samples) {
    if (v.size() < minSamples) continue;
    std::vector<double> a(v.size());
    std::transform(v.begin(), v.end(), a.begin(), [](double x) { return std::fabs(x); });
    out[sys] = 1.4826 * median(std::move(a));
  }
  return out;
}

// The noise model from every satellite's consecutive epochs, normalised to zenith: the GF
// residual of the linear prediction from the two previous epochs and the MW epoch difference
// (over sqrt 2: one epoch's noise).
NoiseModel estimateNoise(const std::vector<Item>& items,
                         const std::map<std::string, std::vector<std::size_t>>& bySat,
                         const std::vector<SelectedEpoch>& epochs, const PreprocessingOptions& opt) {
  std::map<char, std::vector<double>> gf, mw;
  for (const auto& [sat, list] : bySat)
    for (std::size_t n = 1; n < list.size(); ++n) {
      const Item& a = items[list[n - 1]];
      const Item& b = items[list[n]];
      if (!continues(a, b, epochs, opt)) continue;
      mw[sat.front()].push_back((b.mw - a.mw) * b.sinEl / std::sqrt(2.0));
      if (n < 2 || !continues(items[list[n - 2]], a, epochs, opt)) continue;
      const Item& c = items[list[n - 2]];
      const double ta = epochs[a.epochPos].epoch - epochs[c.epochPos].epoch;
      const double tb = epochs[b.epochPos].epoch - epochs[a.epochPos].epoch;
      gf[sat.front()].push_back((b.gf - (a.gf + (a.gf - c.gf) * (tb / ta))) * b.sinEl);
    }
  return {robustSigma(gf, opt.noiseMinSamples), robustSigma(mw, opt.noiseMinSamples)};
}

// The MW statistics of an arc: Welford's running mean and sum of squares, unweighted (the
// scatter) and weighted (West 1979) with w = sin^2(e), the inverse variance of the noise model
// (w = 1 without elevations: then both are the same).
struct ArcStats {
  ArcSummary summary;
  double mean = 0, m2 = 0;     // unweighted
  double wmean = 0, wm2 = 0, wsum = 0;  // weighted
  std::size_t n = 0;
  std::size_t output = 0;
  void add(double x, double w) {
    ++n;
    const double d = x - mean;
    mean += d / static_cast<double>(n);
    m2 += d * (x - mean);
    wsum += w;
    const double dw = x - wmean;
    wmean += dw * (w / wsum);
    wm2 += w * dw * (x - wmean);
  }
  double sigma() const { return n > 1 ? std::sqrt(m2 / static_cast<double>(n - 1)) : 0.0; }
  // The standard deviation of the weighted mean: the unit-weight scatter over sqrt(sum w).
  double sigmaOfMean() const { return n > 1 ? std::sqrt(wm2 / static_cast<double>(n - 1) / wsum) : 0.0; }
};

}  // namespace

ElevationFunction elevationsFrom(ItrsPositions positions, const Eigen::Vector3d& station) {
  const frames::Geodetic g = frames::ecefToGeodetic(station);
  return [positions = std::move(positions), station, g](const time::Epoch& t, const std::vector<std::string>& sats,
                                                        std::vector<double>& elevation) {
    std::vector<std::optional<Eigen::Vector3d>> r;
    positions(t, sats, r);
    elevation.assign(sats.size(), std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 0; i < sats.size() && i < r.size(); ++i)
      if (r[i]) elevation[i] = frames::azimuthElevation(g, *r[i] - station).elevation_rad;
  };
}

ElevationFunction elevationsFrom(const PreciseEphemeris& eph, const Eigen::Vector3d& station) {
  return elevationsFrom([&eph](const time::Epoch& t, const std::vector<std::string>& sats,
                               std::vector<std::optional<Eigen::Vector3d>>& r) { eph.positions(t, sats, r); },
                        station);
}

PreprocessingResult preprocess(const io::RinexObsData& data, const PreprocessingOptions& options,
                               const SignalSelectionOptions& signals, const ElevationFunction& elevation) {
  return preprocess(selectSignals(data, signals), options, elevation);
}

PreprocessingResult preprocess(const std::vector<SelectedEpoch>& epochs,
                               const PreprocessingOptions& opt, const ElevationFunction& elevation) {
  PreprocessingResult res;
  auto& rep = res.report;

  // Step 1: dual-frequency observations, per satellite in time order (with the sine of their
  // elevation, when given).
  std::vector<Item> items;
  const double sinFloor = std::sin(opt.noiseMinElevation_deg * M_PI / 180.0);
  std::vector<std::string> names;
  std::vector<double> el;
  for (std::size_t k = 0; k < epochs.size(); ++k) {
    if (elevation) {
      names.clear();
      for (const auto& o : epochs[k].sats) names.push_back(o.sat);
      elevation(epochs[k].epoch, names, el);
    }
    for (std::size_t j = 0; j < epochs[k].sats.size(); ++j) {
      ++rep.inputObservations;
      const auto& o = epochs[k].sats[j];
      if (!o.dualFrequency() || o.f1_Hz <= 0 || o.f2_Hz <= 0) {
        ++rep.counts["no dual frequency"];
        continue;
      }
      Item it;
      it.epochPos = k;
      it.satPos = j;
      it.obs = &o;
      it.l1m = o.l1_m();
      it.l2m = o.l2_m();
      if (elevation && j < el.size() && std::isfinite(el[j])) it.sinEl = std::max(std::sin(el[j]), sinFloor);
      items.push_back(it);
    }
  }

  // Step 2: receiver clock jumps. Between consecutive epochs, code minus phase of every
  // satellite changes only by twice the ionospheric change and the code noise (metres); a
  // receiver that steers its clock by whole milliseconds in the code but not in the phase
  // makes it jump by the same k * 299792.458 m for all satellites at once.
  {
    std::vector<std::vector<std::size_t>> byEpoch(epochs.size());
    for (std::size_t i = 0; i < items.size(); ++i) byEpoch[items[i].epochPos].push_back(i);
    std::unordered_map<std::string, std::size_t> last;  // satellite -> item of previous epoch
    double cumulative_ms = 0;
    for (std::size_t k = 0; k < epochs.size(); ++k) {
      std::vector<double> d_ms;
      for (const std::size_t i : byEpoch[k]) {
        auto p = last.find(items[i].obs->sat);
        if (p == last.end() || items[p->second].epochPos + 1 != k) continue;
        const Item& a = items[p->second];
        const Item& b = items[i];
        const double dcode = b.obs->p1_m - a.obs->p1_m;
        const double dphase = b.obs->l1_m() - a.obs->l1_m();  // both as in the file
        d_ms.push_back((dcode - dphase) / kMillisecond_m);
      }
      if (opt.repairClockJumps && d_ms.size() >= 2) {
        const double m = median(d_ms);
        const double jump = std::round(m);
        if (jump != 0.0) {
          std::size_t agree = 0;
          for (const double x : d_ms) agree += std::fabs(x - jump) < opt.clockJumpTolerance_ms;
          if (static_cast<double>(agree) >= opt.clockJumpFraction * static_cast<double>(d_ms.size())) {
            cumulative_ms += jump;
            res.clockJumps.push_back({epochs[k].epochIndex, epochs[k].epoch, jump, agree, true});
            ++rep.counts["clock jump repaired"];
          }
        }
      }
      for (const std::size_t i : byEpoch[k]) last[items[i].obs->sat] = i;
      if (cumulative_ms != 0.0)
        for (const std::size_t i : byEpoch[k]) {
          // The phase follows the code: the same range step on both carriers.
          items[i].l1m += cumulative_ms * kMillisecond_m;
          items[i].l2m += cumulative_ms * kMillisecond_m;
        }
    }
  }

  // Combinations. MW (Melbourne 1985, Wuebbena 1985) in wide-lane cycles:
  //   MW = [(f1 L1 - f2 L2)/(f1 - f2) - (f1 P1 + f2 P2)/(f1 + f2)] / lambda_WL,
  // free of geometry, clocks and (first-order) ionosphere: constant along an arc up to noise.
  // GF = L1 - L2 (m): the ionosphere (slowly varying) plus a constant per arc.
  for (auto& it : items) {
    const double f1 = it.obs->f1_Hz, f2 = it.obs->f2_Hz;
    const double lwl = kSpeedOfLight / (f1 - f2);
    it.mw = ((f1 * it.l1m - f2 * it.l2m) / (f1 - f2) -
             (f1 * it.obs->p1_m + f2 * it.obs->p2_m) / (f1 + f2)) /
            lwl;
    it.gf = it.l1m - it.l2m;
  }

  // Step 3: arcs per satellite, with the noise model when the elevations are known.
  std::map<std::string, std::vector<std::size_t>> bySat;
  for (std::size_t i = 0; i < items.size(); ++i) bySat[items[i].obs->sat].push_back(i);
  NoiseModel noise;
  if (elevation) noise = estimateNoise(items, bySat, epochs, opt);
  rep.gfSigmaZenith_m = noise.gf_m;
  rep.mwSigmaZenith_cycles = noise.mw_cycles;
  std::vector<ArcStats> arcs;
  for (auto& [sat, list] : bySat) {
    int arc = -1;
    time::Epoch lastT;
    std::string lastL1, lastL2;
    // GF history of the arc: the two previous epochs.
    double g1 = 0, g2 = 0;
    time::Epoch t1, t2;
    int gn = 0;
    for (std::size_t n = 0; n < list.size(); ++n) {
      Item& it = items[list[n]];
      const auto& o = *it.obs;
      const time::Epoch t = epochs[it.epochPos].epoch;
      const char* reason = nullptr;
      if (arc < 0) {
        reason = "first";
      } else if (t - lastT > opt.maxGap_s) {
        reason = "gap";
      } else if (epochs[it.epochPos].flag == 1) {
        reason = "power failure";
      } else if (opt.useLli && ((o.lli1 | o.lli2) & 1)) {
        reason = "lli";
      } else if (o.codeL1 != lastL1 || o.codeL2 != lastL2) {
        reason = "code change";
      } else {
        ArcStats& a = arcs[static_cast<std::size_t>(arc)];
        // Geometry-free: against the linear prediction from the two previous epochs.
        auto predict = [&](const time::Epoch& at) {
          return gn >= 2 ? g1 + (g1 - g2) * ((at - t1) / (t1 - t2)) : g1;
        };
        auto allowed = [&](const Item& x, const time::Epoch& at) {
          return std::max(opt.gfThreshold_m, opt.gfSigmaFactor * noise.gf(x)) +
                 opt.gfRate_m_per_s * (at - t1);
        };
        bool gfJump = std::fabs(it.gf - predict(t)) > allowed(it, t);
        if (gfJump && n + 1 < list.size()) {
          // A slip shifts the next epochs too; a single bad phase does not: then this epoch
          // is an outlier and the arc goes on.
          const Item& nx = items[list[n + 1]];
          const time::Epoch tn = epochs[nx.epochPos].epoch;
          const bool nextLli = opt.useLli && ((nx.obs->lli1 | nx.obs->lli2) & 1);
          if (!nextLli && tn - t1 <= opt.maxGap_s &&
              std::fabs(nx.gf - predict(tn)) <= allowed(nx, tn)) {
            it.rejected = true;
            ++rep.counts["outlier gf"];
            continue;
          }
        }
        // Melbourne-Wuebbena: against the running mean of the arc.
        const double thr = std::max(
            a.n >= static_cast<std::size_t>(opt.mwMinEpochs)
                ? std::max(opt.mwMin_cycles,
                           opt.mwSigmaFactor * std::max(a.sigma(), opt.mwSigmaFloor_cycles))
                : opt.mwInitial_cycles,
            opt.mwSigmaFactor * noise.mw(it) * std::sqrt(1.0 + 1.0 / static_cast<double>(a.n)));
        const bool mwJump = std::fabs(it.mw - a.wmean) > thr;
        if (mwJump && !gfJump) {
          // A slip moves all later epochs; an outlier only this one: look at the next epoch.
          bool confirmed = true;
          if (n + 1 < list.size()) {
            const Item& nx = items[list[n + 1]];
            const bool nextLli = opt.useLli && ((nx.obs->lli1 | nx.obs->lli2) & 1);
            if (!nextLli && epochs[nx.epochPos].epoch - t <= opt.maxGap_s)
              confirmed = std::fabs(nx.mw - a.wmean) > thr;
          }
          if (!confirmed) {
            it.rejected = true;
            ++rep.counts["outlier mw"];
            continue;
          }
          reason = "mw";
        } else if (gfJump) {
          reason = "gf";
        }
      }
      if (reason) {
        if (arc >= 0) ++rep.counts[std::string("new arc ") + reason];
        arc = static_cast<int>(arcs.size());
        ArcStats a;
        a.summary.arc = arc;
        a.summary.sat = sat;
        a.summary.startReason = reason;
        a.summary.start = t;
        arcs.push_back(a);
        gn = 0;
      }
      arcs[static_cast<std::size_t>(arc)].add(it.mw, it.sinEl > 0 ? it.sinEl * it.sinEl : 1.0);
      it.arc = arc;
      lastT = t;
      lastL1 = o.codeL1;
      lastL2 = o.codeL2;
      g2 = g1;
      t2 = t1;
      g1 = it.gf;
      t1 = t;
      ++gn;
    }
  }

  // Steps 4 and 5: decimation, then arcs with too few output epochs.
  for (auto& it : items) {
    if (it.rejected) continue;
    if (!atMultipleOf(epochs[it.epochPos].epoch, opt.interval_s)) {
      it.rejected = true;
      ++rep.counts["decimated"];
      continue;
    }
    ++arcs[static_cast<std::size_t>(it.arc)].output;
  }
  for (auto& it : items) {
    if (it.rejected) continue;
    if (arcs[static_cast<std::size_t>(it.arc)].output < static_cast<std::size_t>(opt.minArcEpochs)) {
      it.rejected = true;
      ++rep.counts["short arc"];
    }
  }

  // Output in epoch order, then the file's satellite order.
  std::vector<const Item*> kept;
  for (const auto& it : items)
    if (!it.rejected) kept.push_back(&it);
  std::sort(kept.begin(), kept.end(), [](const Item* a, const Item* b) {
    return a->epochPos != b->epochPos ? a->epochPos < b->epochPos : a->satPos < b->satPos;
  });
  res.observations.reserve(kept.size());
  for (const Item* it : kept) {
    const auto& o = *it->obs;
    const IonosphereFree iff{o.f1_Hz, o.f2_Hz};
    IfObservation r;
    r.epochIndex = epochs[it->epochPos].epochIndex;
    r.epoch = epochs[it->epochPos].epoch;
    r.sat = o.sat;
    r.code_m = iff.combine(o.p1_m, o.p2_m);
    r.phase_m = iff.combine(it->l1m, it->l2m);
    r.arc = it->arc;
    r.mw_cycles = it->mw;
    r.gf_m = it->gf;
    r.p1_m = o.p1_m;
    r.p2_m = o.p2_m;
    r.l1_m = it->l1m;
    r.l2_m = it->l2m;
    r.f1_Hz = o.f1_Hz;
    r.f2_Hz = o.f2_Hz;
    r.codeP1 = o.codeP1;
    r.codeP2 = o.codeP2;
    r.codeL1 = o.codeL1;
    r.codeL2 = o.codeL2;
    auto& a = arcs[static_cast<std::size_t>(it->arc)].summary;
    if (a.epochs == 0) a.first = r.epoch;
    a.last = r.epoch;
    ++a.epochs;
    res.observations.push_back(std::move(r));
  }
  for (auto& a : arcs) {
    if (a.summary.epochs == 0) continue;
    a.summary.mwMean_cycles = a.wmean;
    a.summary.mwStd_cycles = a.sigma();
    a.summary.mwMeanSigma_cycles = a.sigmaOfMean();
    a.summary.mwCount = a.n;
    res.arcs.push_back(a.summary);
  }
  rep.keptObservations = res.observations.size();
  rep.arcs = res.arcs.size();
  return res;
}

}  // namespace michi::obs
