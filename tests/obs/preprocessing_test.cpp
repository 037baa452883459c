// Preprocessing on the real ESBC day (Septentrio PolaRx5, 30 s, GPS + QZSS): arcs, MW
// stability, and faults injected into copies of the real data (cycle slips, an outlier, a
// receiver clock jump, LLI, a power failure) found at the epoch where they were put.
#include "obs/preprocessing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "obs/gnss_signals.hpp"
#include "obs/precise_ephemeris.hpp"
#include "support/gps_time.hpp"
#include "support/test_data.hpp"

namespace michi::obs {

namespace {

using test::gpsScales;

constexpr const char* kEsbcCrx = "obs/2020_177/ESBC00DNK_R_20201770000_01D_30S_MO.crx.gz";
constexpr const char* kBadg = "obs/2016_044_orekit/badg0440.16o.Z";

// The ESBC day, GPS and QZSS only (read once: ~1 s).
const io::RinexObsData& esbc() {
  static const io::RinexObsData d = [] {
    io::RinexObsOptions o;
    o.systems = {'G', 'J'};
    return io::readRinexObs(test::dataFile(kEsbcCrx), gpsScales(), o);
  }();
  return d;
}

const PreprocessingResult& baseline() {
  static const PreprocessingResult r = preprocess(esbc());
  return r;
}

// Adds `delta` to observation `type` of `sat` from epoch `from` on (to the end, or only at
// `from` when once).
void inject(io::RinexObsData& d, const std::string& sat, const std::string& type,
            std::size_t from, double delta, bool once = false) {
  const int i = d.header.obsIndex(sat[0], type);
  ASSERT_GE(i, 0) << type;
  for (std::size_t k = from; k < d.epochs.size() && (!once || k == from); ++k)
    for (auto& s : d.epochs[k].sats)
      if (s.sat == sat) s.values[static_cast<std::size_t>(i)] += delta;
}

std::vector<ArcSummary> arcsOf(const PreprocessingResult& r, const std::string& sat) {
  std::vector<ArcSummary> out;
  for (const auto& a : r.arcs)
    if (a.sat == sat) out.push_back(a);
  return out;
}

constexpr const char* kCodSp3 = "sp3/2020_176-177/COD0MGXFIN_20201770000_01D_05M_ORB.SP3";

// The elevations seen from ESBC (its RINEX header position) with the CODE orbits of the day.
ElevationFunction esbcElevations() {
  static const PreciseEphemeris eph({test::dataFile(kCodSp3)}, {}, gpsScales());
  return elevationsFrom(eph, esbc().header.approxPosition_m);
}

// G05 is tracked from the first epoch of the day for 2 h 20 min without a slip (baseline:
// one arc from 00:00:00).
constexpr const char* kSat = "G05";

}  // namespace

TEST(Preprocessing, EsbcDayArcsPlausible) {
  MICHI_REQUIRE_DATA(kEsbcCrx);
  const auto& r = baseline();
  const auto& d = esbc();
  ASSERT_FALSE(r.observations.empty());
  // 2880 epochs at 30 s -> 288 at 300 s; every output epoch is a multiple of 300 s.
  std::set<std::size_t> epochs;
  for (const auto& o : r.observations) {
    epochs.insert(o.epochIndex);
    EXPECT_EQ(o.epochIndex % 10, 0u) << o.epochIndex;  // epoch k is 00:00:00 + 30 s * k
  }
  EXPECT_LE(epochs.size(), 288u);
  EXPECT_GT(epochs.size(), 280u);
  EXPECT_TRUE(std::is_sorted(r.observations.begin(), r.observations.end(),
                             [](const auto& a, const auto& b) { return a.epoch < b.epoch; }));
  EXPECT_TRUE(r.clockJumps.empty());  // the PolaRx5 steers its clock: no ms jumps
  // Arcs: a GPS satellite passes over Denmark 2-3 times a day (and one pass may be cut by a
  // slip), QZSS J02/J03 (quasi-zenith / geostationary) stay in view all day.
  std::map<std::string, int> perSat;
  std::set<int> ids;
  for (const auto& a : r.arcs) {
    ++perSat[a.sat];
    EXPECT_TRUE(ids.insert(a.arc).second);
    EXPECT_GE(a.epochs, 5u);
  }
  std::vector<int> gps;
  for (const auto& [s, n] : perSat)
    if (s[0] == 'G') gps.push_back(n);
  EXPECT_GE(gps.size(), 30u);  // 31 GPS satellites were active in June 2020
  std::sort(gps.begin(), gps.end());
  EXPECT_EQ(gps[gps.size() / 2], 2);
  EXPECT_GE(gps.front(), 1);
  EXPECT_LE(gps.back(), 5);
  EXPECT_EQ(perSat.at("J02"), 1);
  EXPECT_EQ(perSat.at("J03"), 1);
  EXPECT_GT(r.arcs.size(), 60u);
  EXPECT_LT(r.arcs.size(), 110u);
  // Counts add up.
  std::size_t rejected = 0;
  for (const auto& [k, v] : r.report.counts)
    if (k == "no dual frequency" || k == "decimated" || k == "short arc" || k.starts_with("outlier"))
      rejected += v;
  EXPECT_EQ(r.report.inputObservations, r.report.keptObservations + rejected);
  EXPECT_EQ(r.report.arcs, r.arcs.size());
  // Input: all G and J records of the day (rinex_obs_test: convbin counts G + J).
  std::size_t gj = 0;
  for (const auto& e : d.epochs) gj += e.sats.size();
  EXPECT_EQ(r.report.inputObservations, gj);
  // The IF combination: alpha = f1^2/(f1^2-f2^2) = 2.54573, beta = -1.54573.
  const auto& o = r.observations.front();
  const double a = kFrequencyL1 * kFrequencyL1 / (kFrequencyL1 * kFrequencyL1 - kFrequencyL2 * kFrequencyL2);
  EXPECT_NEAR(a, 2.545727780, 1e-9);
  EXPECT_NEAR(o.code_m, a * o.p1_m + (1 - a) * o.p2_m, 1e-6);
  EXPECT_NEAR(o.phase_m, a * o.l1_m + (1 - a) * o.l2_m, 1e-6);
  EXPECT_NEAR(o.gf_m, o.l1_m - o.l2_m, 1e-9);
  // IF code minus IF phase: the ambiguity (constant per arc) plus code noise/multipath (~1 m).
  std::map<int, std::pair<double, double>> minmax;
  for (const auto& x : r.observations) {
    const double v = x.code_m - x.phase_m;
    auto [it, fresh] = minmax.try_emplace(x.arc, v, v);
    if (!fresh) it->second = {std::min(it->second.first, v), std::max(it->second.second, v)};
  }
  std::size_t wide = 0;
  for (const auto& [arc, mm] : minmax) wide += (mm.second - mm.first > 15.0) ? 1 : 0;
  EXPECT_EQ(wide, 0u);
}

// MW along an arc: constant (the wide-lane ambiguity plus hardware biases) up to the noise of
// the narrow-lane code, sigma(MW) ~ 0.71 sigma(P) / 0.862 m per cycle. ESBC shows a median
// standard deviation of 0.22 wide-lane cycles over the arcs of at least 100 min (90 % below
// 0.40, all below 0.53: the low-elevation ends of the passes carry most of it), i.e. a code
// noise of ~0.27 m. A wrong combination or a missed slip would give whole cycles.
TEST(Preprocessing, MelbourneWuebbenaStablePerArc) {
  MICHI_REQUIRE_DATA(kEsbcCrx);
  const auto& r = baseline();
  std::vector<double> sd;
  for (const auto& a : r.arcs)
    if (a.epochs >= 20) {
      sd.push_back(a.mwStd_cycles);
      EXPECT_GE(a.mwCount, 10 * (a.epochs - 1));  // the statistics run at the file's 30 s
    }
  ASSERT_GT(sd.size(), 50u);
  std::sort(sd.begin(), sd.end());
  EXPECT_LT(sd[sd.size() / 2], 0.30);
  EXPECT_LT(sd.back(), 0.70);
  // Per arc, the MW values output agree with the arc mean within 5 sigma + 1 cycle.
  std::map<int, const ArcSummary*> byId;
  for (const auto& a : r.arcs) byId[a.arc] = &a;
  for (const auto& o : r.observations) {
    const auto* a = byId.at(o.arc);
    EXPECT_LT(std::fabs(o.mw_cycles - a->mwMean_cycles), 5 * a->mwStd_cycles + 1.0) << o.sat;
  }
}

// A 1-cycle slip on L1 (GF +0.19 m, MW +1 WL cycle) and one on L2 (GF -0.24 m, MW -1).
TEST(Preprocessing, InjectedOneCycleSlipsFoundAtTheirEpoch) {
  MICHI_REQUIRE_DATA(kEsbcCrx);
  ASSERT_EQ(arcsOf(baseline(), kSat).front().start, esbc().epochs[0].epoch);
  for (const char* type : {"L1C", "L2W"}) {
    for (const std::size_t k : {100u, 105u}) {  // 00:50:00 (an output epoch), 00:52:30 (not)
      SCOPED_TRACE(std::string(type) + " at epoch " + std::to_string(k));
      auto d = esbc();
      inject(d, kSat, type, k, 1.0);
      const auto r = preprocess(d);
      const auto arcs = arcsOf(r, kSat);
      const auto base = arcsOf(baseline(), kSat);
      ASSERT_EQ(arcs.size(), base.size() + 1);
      EXPECT_EQ(arcs[0].start, d.epochs[0].epoch);
      EXPECT_EQ(arcs[1].start, d.epochs[k].epoch);  // exactly the slip epoch
      EXPECT_EQ(arcs[1].startReason, "gf");
      // The first output epoch of the new arc: the slip epoch or the next multiple of 300 s.
      EXPECT_EQ(arcs[1].first, d.epochs[(k + 9) / 10 * 10].epoch);
      // The other satellites are untouched.
      EXPECT_EQ(r.arcs.size(), baseline().arcs.size() + 1);
    }
  }
}

// A pseudorange outlier (+20 m on C1C at one epoch): MW jumps by ~12 cycles at that epoch
// only, so the epoch is rejected and the arc goes on.
TEST(Preprocessing, InjectedCodeOutlierRejectedNotASlip) {
  MICHI_REQUIRE_DATA(kEsbcCrx);
  auto d = esbc();
  inject(d, kSat, "C1C", 150, 20.0, true);
  const auto r = preprocess(d);
  EXPECT_EQ(r.report.counts.at("outlier mw"), baseline().report.counts.at("outlier mw") + 1);
  EXPECT_EQ(arcsOf(r, kSat).size(), arcsOf(baseline(), kSat).size());
  for (const auto& o : r.observations) EXPECT_FALSE(o.sat == kSat && o.epochIndex == 150);
}

// A receiver clock jump of +1 ms in every pseudorange from epoch 1000 on (phases not
// following, as in receivers that steer only the code): detected at epoch 1000, repaired in
// the phases (no new arcs), IF code minus IF phase unchanged.
TEST(Preprocessing, InjectedReceiverClockJumpDetectedAndRepaired) {
  MICHI_REQUIRE_DATA(kEsbcCrx);
  auto d = esbc();
  const double ms = kSpeedOfLight * 1e-3;
  for (std::size_t k = 1000; k < d.epochs.size(); ++k)
    for (auto& s : d.epochs[k].sats) {
      const auto& types = d.header.obsTypes.at(s.system());
      for (std::size_t i = 0; i < types.size(); ++i)
        if (types[i][0] == 'C') s.values[i] += ms;
    }
  const auto r = preprocess(d);
  ASSERT_EQ(r.clockJumps.size(), 1u);
  EXPECT_EQ(r.clockJumps[0].epochIndex, 1000u);
  EXPECT_EQ(r.clockJumps[0].jump_ms, 1.0);
  EXPECT_TRUE(r.clockJumps[0].repaired);
  EXPECT_GT(r.clockJumps[0].satellites, 8u);
  EXPECT_EQ(r.report.counts.at("clock jump repaired"), 1u);
  const auto& b = baseline();
  ASSERT_EQ(r.arcs.size(), b.arcs.size());
  ASSERT_EQ(r.observations.size(), b.observations.size());
  for (std::size_t i = 0; i < r.observations.size(); ++i) {
    const auto& x = r.observations[i];
    const auto& y = b.observations[i];
    ASSERT_EQ(x.arc, y.arc);
    EXPECT_NEAR(x.code_m - x.phase_m, y.code_m - y.phase_m, 1e-6);
    EXPECT_NEAR(x.mw_cycles, y.mw_cycles, 1e-6);
    if (x.epochIndex >= 1000) {
      EXPECT_NEAR(x.code_m - y.code_m, ms, 1e-6);
    }
  }
  // Without repair the MW sees a -348 000-cycle jump at once: a new arc for every satellite
  // of epoch 1000.
  PreprocessingOptions no;
  no.repairClockJumps = false;
  const auto u = preprocess(d, no);
  EXPECT_TRUE(u.clockJumps.empty());
  EXPECT_GE(u.report.counts.at("new arc mw"),
            b.report.counts.at("new arc mw") + r.clockJumps[0].satellites);
}

TEST(Preprocessing, LliAndPowerFailureStartArcs) {
  MICHI_REQUIRE_DATA(kEsbcCrx);
  {
    auto d = esbc();
    const int i = d.header.obsIndex('G', "L1C");
    for (auto& s : d.epochs[200].sats)
      if (s.sat == kSat) s.lli[static_cast<std::size_t>(i)] = 1;
    const auto arcs = arcsOf(preprocess(d), kSat);
    ASSERT_EQ(arcs.size(), arcsOf(baseline(), kSat).size() + 1);
    EXPECT_EQ(arcs[1].start, d.epochs[200].epoch);
    EXPECT_EQ(arcs[1].startReason, "lli");
    PreprocessingOptions o;
    o.useLli = false;
    EXPECT_EQ(arcsOf(preprocess(d, o), kSat).size(), arcsOf(baseline(), kSat).size());
  }
  {
    auto d = esbc();
    d.epochs[600].flag = 1;
    const auto r = preprocess(d);
    EXPECT_GT(r.report.counts.at("new arc power failure"), 8u);
  }
}

TEST(Preprocessing, NoDecimationAndOptions) {
  MICHI_REQUIRE_DATA(kEsbcCrx);
  PreprocessingOptions o;
  o.interval_s = 0;
  const auto r = preprocess(esbc(), o);
  EXPECT_EQ(r.report.counts.count("decimated"), 0u);
  // Roughly ten times the 300 s output (short arcs count at 30 s now, so a few more).
  EXPECT_GT(r.observations.size(), 9 * baseline().observations.size());
  EXPECT_LT(r.observations.size(), 11 * baseline().observations.size());
}

// RINEX 2 (Javad TRE_G3TH at BADG, 5 h of 2016, C1 P2 L1 L2): runs, with plausible arcs.
// Its MW is noisier than ESBC's (median standard deviation 0.62 cycles: semi-codeless P2 of
// 2016), and the receiver sets LLI often on a few satellites (G04: 85 epochs), each a new arc.
TEST(Preprocessing, Rinex2File) {
  MICHI_REQUIRE_DATA(kBadg);
  const auto d = io::readRinexObs(test::dataFile(kBadg), gpsScales());
  const auto r = preprocess(d);
  ASSERT_FALSE(r.observations.empty());
  EXPECT_EQ(r.observations.front().codeP1, "C1");
  std::map<std::string, int> perSat;
  for (const auto& a : r.arcs) ++perSat[a.sat];
  EXPECT_GT(perSat.size(), 15u);
  for (const auto& [s, n] : perSat) EXPECT_LE(n, 4) << s;  // 5 hours: at most one pass + slips
  std::vector<double> sd;
  for (const auto& a : r.arcs) sd.push_back(a.mwStd_cycles);
  std::sort(sd.begin(), sd.end());
  EXPECT_LT(sd[sd.size() / 2], 0.8);
  EXPECT_GT(r.report.counts.at("new arc lli"), 100u);
}

}  // namespace michi::obs

namespace michi::obs {

// The noise model on the real ESBC day (PolaRx5, 30 s), elevations from the CODE orbits. The
// model can only loosen the tests, so the arcs are at most those without it, and the injected
// 1-cycle slips of InjectedOneCycleSlipsFoundAtTheirEpoch (G05 at 00:50 and 00:52:30, 40-45 deg
// of elevation) are still found at their epoch. The noise at zenith is that of a geodetic
// receiver: GF prediction residual of a few mm (ESBC: 99 % of all residuals below 2.5 cm, see
// PreprocessingOptions), MW epoch differences far below the 0.22-cycle median arc scatter of
// MelbourneWuebbenaStablePerArc (the receiver smooths its code and multipath varies over
// minutes: the arc scatter, not the epoch noise, then sets the MW threshold).
TEST(Preprocessing, NoiseModelWithRealElevations) {
  MICHI_REQUIRE_DATA(kEsbcCrx);
  MICHI_REQUIRE_DATA(kCodSp3);
  const PreprocessingResult r = preprocess(esbc(), {}, {}, esbcElevations());
  for (const char sys : {'G', 'J'}) {
    SCOPED_TRACE(std::string(1, sys));
    ASSERT_TRUE(r.report.gfSigmaZenith_m.count(sys));
    std::printf("ESBC %c: GF residual %.2f mm, MW %.3f cycles at zenith\n", sys,
                1e3 * r.report.gfSigmaZenith_m.at(sys), r.report.mwSigmaZenith_cycles.at(sys));
    EXPECT_GT(r.report.gfSigmaZenith_m.at(sys), 0.0005);
    EXPECT_LT(r.report.gfSigmaZenith_m.at(sys), 0.008);
    EXPECT_GT(r.report.mwSigmaZenith_cycles.at(sys), 0.02);
    EXPECT_LT(r.report.mwSigmaZenith_cycles.at(sys), 0.22);
  }
  EXPECT_LE(r.arcs.size(), baseline().arcs.size());
  EXPECT_GE(r.arcs.size() + 5, baseline().arcs.size());
  for (const char* type : {"L1C", "L2W"}) {
    for (const std::size_t k : {100u, 105u}) {
      SCOPED_TRACE(std::string(type) + " at epoch " + std::to_string(k));
      auto d = esbc();
      inject(d, kSat, type, k, 1.0);
      const auto arcs = arcsOf(preprocess(d, {}, {}, esbcElevations()), kSat);
      ASSERT_EQ(arcs.size(), arcsOf(r, kSat).size() + 1);
      EXPECT_EQ(arcs[1].start, d.epochs[k].epoch);
    }
  }
}

}  // namespace michi::obs
