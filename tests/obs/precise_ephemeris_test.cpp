#include "obs/precise_ephemeris.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Geometry>

#include "support/kepler.hpp"
#include "support/test_data.hpp"

namespace michi::obs {

namespace {

constexpr const char* kCod = "sp3/2020_176-177/COD0MGXFIN_20201770000_01D_05M_ORB.SP3";
constexpr const char* kGrg176 = "sp3/2020_176-177/GRG0MGXFIN_20201760000_01D_15M_ORB.SP3.gz";
constexpr const char* kGrg177 = "sp3/2020_176-177/GRG0MGXFIN_20201770000_01D_15M_ORB.SP3.gz";
constexpr const char* kGrgClk = "sp3/2020_176-177/GRG0MGXFIN_20201770000_01D_30S_CLK.CLK.gz";

const time::TimeScales& scales() {
  static const time::TimeScales s(nullptr);  // GPS-time files only
  return s;
}

time::Epoch gpst(int y, int m, int d, int h, int mi = 0, double s = 0.0) {
  return scales().fromCivil({y, m, d, h, mi, s}, time::TimeScale::GPST);
}

const io::Sp3Data& cod() {
  static const io::Sp3Data d = io::readSp3(test::dataFile(kCod), scales());
  return d;
}

Eigen::Vector3d toVector(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

}  // namespace

// Hold-out: every second epoch of the CODE 5 min orbit dropped (10 min samples left), the
// dropped epochs interpolated with the order-10 polynomial and compared with the file.
// Interior epochs only (a centred window of 11 samples). Measured: median 1.34 mm, worst 3.4 mm
// (R19), GPS+QZSS worst 3.3 mm, the same for orders 8, 10 and 12: the floor is the file's own
// sample noise, not the interpolator. Checked independently: exact rational Lagrange in Python
// on G05 gives the same median (1.36 mm); the 8th differences of G05 X are 87 mm rms where the
// 1 mm rounding of SP3 alone would give 33 mm and the orbit's own signal 9 mm. The < 1 mm
// accuracy of the interpolator itself is shown on a noise-free orbit below.
TEST(PreciseEphemeris, HoldOutCode5Min) {
  MICHI_REQUIRE_DATA(kCod);
  io::Sp3Data thin = cod();
  thin.epochs.clear();
  for (std::size_t i = 0; i < cod().epochs.size(); i += 2) thin.epochs.push_back(cod().epochs[i]);
  thin.header.interval_s = 600.0;
  const PreciseEphemeris pe({thin}, {});
  double worst = 0.0, worstGps = 0.0;
  std::string worstSat;
  std::vector<double> errors;
  for (std::size_t i = 11; i + 11 < cod().epochs.size(); i += 2) {
    const auto& e = cod().epochs[i];
    for (const auto& r : e.records) {
      if (!r.position_m) continue;
      Eigen::Vector3d p;
      if (!pe.position(r.sat, e.time, p)) continue;
      const double err = (p - toVector(*r.position_m)).norm();
      if (err > worst) worst = err, worstSat = r.sat;
      if (r.sat[0] == 'G' || r.sat[0] == 'J') worstGps = std::max(worstGps, err);
      errors.push_back(err);
    }
  }
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2];
  std::printf("hold-out 10 min -> 5 min: %zu points, median %.3f mm, worst %.3f mm (%s), "
              "GPS+QZSS worst %.3f mm\n", errors.size(), median * 1e3, worst * 1e3,
              worstSat.c_str(), worstGps * 1e3);
  EXPECT_GT(errors.size(), 10000u);
  EXPECT_LT(median, 2e-3);
  EXPECT_LT(worst, 5e-3);
  // The same 11 nodes in exact rational arithmetic (Python fractions, G05 at epoch 101 =
  // 08:25 from the 10 min samples 90, 92, ..., 110): X 649237.122079388, Y 25011813.061586499,
  // Z 8468826.328703720 m.
  Eigen::Vector3d p;
  ASSERT_TRUE(pe.position("G05", cod().epochs[101].time, p));
  EXPECT_NEAR(p.x(), 649237.122079388, 1e-6);
  EXPECT_NEAR(p.y(), 25011813.061586499, 1e-6);
  EXPECT_NEAR(p.z(), 8468826.328703720, 1e-6);
  // At a node the polynomial returns the sample itself.
  const auto& e = cod().epochs[100];
  ASSERT_TRUE(pe.position(e.records[0].sat, e.time, p));
  EXPECT_LT((p - toVector(*e.records[0].position_m)).norm(), 1e-6);
}

// A noise-free GPS-like orbit (Kepler, a = 26560 km, e = 0.01, i = 55 deg) written in a frame
// turning with the Earth, as SP3 positions are, sampled every 15 min (the IGS final interval):
// the positions and velocities at the 7.5 min mid-points against the analytic truth.
// Truncation bound of the order-10 Lagrange remainder there: ~5e-5 m.
TEST(PreciseEphemeris, NoiseFreeOrbit15MinBelow1mm) {
  constexpr double kGm = 3.986004418e14, kOmega = 7.2921151467e-5;
  const test::KeplerElements el{26560e3, 0.01, 55.0 * M_PI / 180.0, 0.3, 1.0, 0.2};
  auto truth = [&](double t, Eigen::Vector3d& r, Eigen::Vector3d& v) {
    const auto s = test::keplerState(el, t, kGm);
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(-kOmega * t, Eigen::Vector3d::UnitZ()).matrix();
    r = rot * s.r;
    v = rot * s.v - Eigen::Vector3d(0, 0, kOmega).cross(r);
  };
  const auto t0 = gpst(2020, 6, 25, 0);
  io::Sp3Data d;
  d.header.interval_s = 900.0;
  for (int k = 0; k <= 96; ++k) {
    io::Sp3Epoch e;
    e.time = t0 + 900.0 * k;
    io::Sp3Record rec;
    rec.sat = "G01";
    Eigen::Vector3d r, v;
    truth(900.0 * k, r, v);
    rec.position_m = std::array<double, 3>{r.x(), r.y(), r.z()};
    e.records.push_back(rec);
    d.epochs.push_back(e);
  }
  const PreciseEphemeris pe({d}, {});
  double worstR = 0.0, worstV = 0.0;
  for (int k = 5; k < 91; ++k) {
    const double t = 900.0 * k + 450.0;
    Eigen::Vector3d r, v, rt, vt;
    ASSERT_TRUE(pe.position("G01", t0 + t, r, &v));
    truth(t, rt, vt);
    worstR = std::max(worstR, (r - rt).norm());
    worstV = std::max(worstV, (v - vt).norm());
  }
  std::printf("noise-free orbit, 15 min samples: worst position %.2e m, velocity %.2e m/s\n",
              worstR, worstV);
  EXPECT_LT(worstR, 1e-3);
  EXPECT_LT(worstV, 1e-6);
}

// The velocity of the interpolator (derivative of the polynomial) against a fourth-order
// central difference of its positions, (8 (r(t+h) - r(t-h)) - (r(t+2h) - r(t-2h))) / 12h with
// h = 1 s: truncation ~ |r^(5)| h^4 / 30 ~ 1e-12 m/s, rounding of the 26000 km ~ 1e-8 m/s.
// And the speed is plausible for MEO in ITRS.
TEST(PreciseEphemeris, VelocityIsTheDerivative) {
  MICHI_REQUIRE_DATA(kCod);
  const PreciseEphemeris pe({cod()}, {});
  double worst = 0.0;
  for (const std::string sat : {"G05", "G12", "J01", "E11"}) {
    for (double s : {1234.5, 40000.0, 80321.0}) {
      const auto t = cod().epochs.front().time + s;
      Eigen::Vector3d r, v, p1, m1, p2, m2;
      ASSERT_TRUE(pe.position(sat, t, r, &v)) << sat;
      ASSERT_TRUE(pe.position(sat, t + 1.0, p1) && pe.position(sat, t - 1.0, m1));
      ASSERT_TRUE(pe.position(sat, t + 2.0, p2) && pe.position(sat, t - 2.0, m2));
      const Eigen::Vector3d fd = (8.0 * (p1 - m1) - (p2 - m2)) / 12.0;
      worst = std::max(worst, (v - fd).norm());
      if (sat[0] == 'G') {
        EXPECT_GT(v.norm(), 1500.0);
        EXPECT_LT(v.norm(), 4500.0);
      }
    }
  }
  std::printf("velocity vs 4th-order central difference: worst %.2e m/s\n", worst);
  EXPECT_LT(worst, 1e-7);
}

// The interpolator (prefix/suffix products, O(n) per basis function, window search bounded to
// n samples) against the textbook form it replaced (triple loop over the same window), on the
// real CODE orbit with a gap, at the ends and near the gap: positions equal to 1e-6 m and
// velocities to 1e-8 m/s (measured 1.5e-7 m and 1.7e-9 m/s: rounding of differences of 1e7 m
// times basis functions up to ~1e2 in the shifted windows of the ends).
TEST(PreciseEphemeris, MatchesTheTextbookLagrangeForm) {
  MICHI_REQUIRE_DATA(kCod);
  io::Sp3Data d = cod();
  for (std::size_t i = 100; i <= 102; ++i)
    std::erase_if(d.epochs[i].records, [](const io::Sp3Record& r) { return r.sat == "G05"; });
  const PreciseEphemeris pe({d}, {});
  // The samples of G05 as the class keeps them.
  std::vector<std::pair<time::Epoch, Eigen::Vector3d>> v;
  for (const auto& e : d.epochs)
    for (const auto& r : e.records)
      if (r.sat == "G05" && r.position_m) v.emplace_back(e.time, toVector(*r.position_m));
  const double h = 300.0;
  const std::size_t n = 11;
  // Textbook: centred window inside the run of regular samples, L_j and dL_j/dx by products.
  auto reference = [&](const time::Epoch& t, Eigen::Vector3d& r, Eigen::Vector3d& dv) {
    std::size_t i = 0;
    while (i < v.size() && !(t < v[i].first)) ++i;
    const std::size_t k = i == 0 ? 0 : i - 1;
    std::size_t a = k, b = k;
    while (a > 0 && v[a].first - v[a - 1].first <= 1.5 * h) --a;
    while (b + 1 < v.size() && v[b + 1].first - v[b].first <= 1.5 * h) ++b;
    std::size_t start = i >= (n + 1) / 2 ? i - (n + 1) / 2 : 0;
    start = std::clamp(start, a, b + 1 - n);
    std::vector<double> x(n);
    for (std::size_t j = 0; j < n; ++j) x[j] = (v[start + j].first - v[start].first) / h;
    const double xt = (t - v[start].first) / h;
    const std::size_t c = start + n / 2;
    r.setZero();
    dv.setZero();
    for (std::size_t j = 0; j < n; ++j) {
      double l = 1.0, dl = 0.0;
      for (std::size_t m = 0; m < n; ++m)
        if (m != j) l *= (xt - x[m]) / (x[j] - x[m]);
      for (std::size_t kk = 0; kk < n; ++kk) {
        if (kk == j) continue;
        double q = 1.0 / (x[j] - x[kk]);
        for (std::size_t m = 0; m < n; ++m)
          if (m != j && m != kk) q *= (xt - x[m]) / (x[j] - x[m]);
        dl += q;
      }
      r += l * (v[start + j].second - v[c].second);
      dv += dl * (v[start + j].second - v[c].second);
    }
    r += v[c].second;
    dv /= h;
  };
  double worstR = 0.0, worstV = 0.0;
  int compared = 0;
  const auto t0 = d.epochs.front().time;
  for (double s = -250.0; s < 86400.0 + 250.0; s += 97.3) {
    const time::Epoch t = t0 + s;
    Eigen::Vector3d r, vel, rr, vr;
    if (!pe.position("G05", t, r, &vel)) continue;
    reference(t, rr, vr);
    worstR = std::max(worstR, (r - rr).norm());
    worstV = std::max(worstV, (vel - vr).norm());
    ++compared;
  }
  // At the samples themselves (a node of the window).
  for (std::size_t i = 0; i < v.size(); i += 7) {
    Eigen::Vector3d r, vel, rr, vr;
    if (!pe.position("G05", v[i].first, r, &vel)) continue;
    reference(v[i].first, rr, vr);
    worstR = std::max(worstR, (r - rr).norm());
    worstV = std::max(worstV, (vel - vr).norm());
    EXPECT_LT((r - v[i].second).norm(), 1e-6);
    ++compared;
  }
  std::printf("vs textbook Lagrange: %d epochs, worst position %.2e m, velocity %.2e m/s\n",
              compared, worstR, worstV);
  EXPECT_GT(compared, 850);
  EXPECT_LT(worstR, 1e-6);
  EXPECT_LT(worstV, 1e-8);
}

// Clocks of the GRG 30 s CLK file against the clocks of the GRG SP3 at its 15 min epochs.
TEST(PreciseEphemeris, GrgClkAgreesWithGrgSp3Clocks) {
  MICHI_REQUIRE_DATA(kGrg177);
  MICHI_REQUIRE_DATA(kGrgClk);
  const auto sp3 = io::readSp3(test::dataFile(kGrg177), scales());
  const PreciseEphemeris withClk({sp3}, {io::readRinexClock(test::dataFile(kGrgClk), scales())});
  const PreciseEphemeris sp3Only({sp3}, {});
  EXPECT_DOUBLE_EQ(withClk.clockInterval_s(), 30.0);
  double worst = 0.0, sum2 = 0.0;
  std::size_t n = 0;
  for (const auto& e : sp3.epochs)
    for (const auto& r : e.records) {
      if (!r.clock_s) continue;
      ASSERT_EQ(withClk.clockSource(r.sat), "clk") << r.sat;
      const auto c = withClk.clock(r.sat, e.time);
      const auto s = sp3Only.clock(r.sat, e.time);
      ASSERT_TRUE(s);
      ASSERT_DOUBLE_EQ(*s, *r.clock_s);
      if (!c) continue;  // G21 misses one CLK sample
      const double d = *c - *r.clock_s;
      worst = std::max(worst, std::abs(d));
      sum2 += d * d;
      ++n;
    }
  std::printf("GRG CLK - GRG SP3 clocks: %zu epochs, worst %.4f ns, rms %.4f ns\n", n,
              worst * 1e9, std::sqrt(sum2 / static_cast<double>(n)) * 1e9);
  EXPECT_GT(n, 7000u);
  // Measured: worst 0.5 ps, rms 0.3 ps over 7200 epochs: SP3 writes the clock to 1e-6 us =
  // 1 ps, i.e. the two files carry the same solution and differ by the SP3 rounding only.
  EXPECT_LT(worst, 0.1e-9);
  EXPECT_LT(worst, 0.6e-12);
  // Linear between two 30 s samples.
  const auto a = withClk.clock("G05", gpst(2020, 6, 25, 12));
  const auto b = withClk.clock("G05", gpst(2020, 6, 25, 12, 0, 30.0));
  const auto m = withClk.clock("G05", gpst(2020, 6, 25, 12, 0, 10.0));
  ASSERT_TRUE(a && b && m);
  EXPECT_DOUBLE_EQ(*a, -0.153531481559E-04);  // CLK line 108249
  EXPECT_NEAR(*m, *a + (*b - *a) / 3.0, 1e-18);
  // No extrapolation beyond the last sample (23:59:30).
  EXPECT_FALSE(withClk.clock("G05", gpst(2020, 6, 26, 0, 0, 10.0)));
}

// Two GRG days merged: the window runs across midnight; an epoch written in both (made by
// splitting the CODE day at 12:00 into two "files" both holding 12:00) is kept once and the
// result equals the unsplit one.
TEST(PreciseEphemeris, ConsecutiveFilesMerge) {
  MICHI_REQUIRE_DATA(kGrg176);
  MICHI_REQUIRE_DATA(kGrg177);
  MICHI_REQUIRE_DATA(kCod);
  const auto d176 = io::readSp3(test::dataFile(kGrg176), scales());
  const auto d177 = io::readSp3(test::dataFile(kGrg177), scales());
  const PreciseEphemeris two({d177, d176}, {});  // any order
  Eigen::Vector3d p;
  EXPECT_TRUE(two.position("G05", gpst(2020, 6, 24, 23, 52, 30.0), p));
  const PreciseEphemeris one({d176}, {});
  EXPECT_TRUE(one.position("G05", gpst(2020, 6, 24, 23, 52, 30.0), p));   // extrapolated 7.5 min
  EXPECT_FALSE(one.position("G05", gpst(2020, 6, 25, 0, 1, 0.0), p));     // beyond one interval
  EXPECT_EQ(two.duplicateEpochs(), 0u);

  io::Sp3Data am = cod(), pm = cod();
  am.epochs.resize(145);                           // 00:00 .. 12:00
  pm.epochs.erase(pm.epochs.begin(), pm.epochs.begin() + 144);  // 12:00 .. 24:00
  const PreciseEphemeris split({am, pm}, {});
  const PreciseEphemeris whole({cod()}, {});
  EXPECT_EQ(split.duplicateEpochs(), 1u);
  Eigen::Vector3d a, b;
  for (double s : {43000.0, 43200.0, 43410.0}) {
    const auto t = cod().epochs.front().time + s;
    ASSERT_TRUE(split.position("G12", t, a));
    ASSERT_TRUE(whole.position("G12", t, b));
    EXPECT_EQ(a, b);
  }
}

// Refusals: more than one interval outside the data, inside a gap, a manoeuvre sample.
TEST(PreciseEphemeris, RefusesExtrapolationGapsAndManoeuvres) {
  MICHI_REQUIRE_DATA(kCod);
  io::Sp3Data d = cod();
  // A gap of G05: epochs 100..102 removed (an 20 min hole); a manoeuvre flag on G07 at 200.
  for (std::size_t i = 100; i <= 102; ++i)
    std::erase_if(d.epochs[i].records, [](const io::Sp3Record& r) { return r.sat == "G05"; });
  for (auto& r : d.epochs[200].records)
    if (r.sat == "G07") r.maneuver = true;
  const PreciseEphemeris pe({d}, {});
  EXPECT_EQ(pe.droppedManoeuvreSamples(), 1u);
  const auto t0 = d.epochs.front().time;
  const auto t1 = d.epochs.back().time;  // 2020-06-26 00:00
  Eigen::Vector3d p;
  EXPECT_TRUE(pe.position("G12", t1 + 299.0, p));
  EXPECT_FALSE(pe.position("G12", t1 + 301.0, p));
  EXPECT_TRUE(pe.position("G12", t0 - 299.0, p));
  EXPECT_FALSE(pe.position("G12", t0 - 301.0, p));
  EXPECT_FALSE(pe.position("G05", d.epochs[101].time, p));        // in the gap
  EXPECT_FALSE(pe.position("G05", d.epochs[99].time + 60.0, p));  // between 99 and 103
  EXPECT_TRUE(pe.position("G05", d.epochs[99].time, p));          // last sample before it
  EXPECT_TRUE(pe.position("G05", d.epochs[99].time - 60.0, p));   // window shifted left
  EXPECT_TRUE(pe.position("G05", d.epochs[103].time + 60.0, p));  // window shifted right
  EXPECT_FALSE(pe.position("G07", d.epochs[200].time, p));
  EXPECT_TRUE(pe.position("G07", d.epochs[230].time, p));
  EXPECT_FALSE(pe.position("G99", t0, p));
}

// Clock gaps and events, the SP3 fallback and the satellites left without products: COD SP3
// has J01-J03, the GRG CLK file no QZSS.
TEST(PreciseEphemeris, ClockGapsEventsAndMissingProducts) {
  MICHI_REQUIRE_DATA(kCod);
  MICHI_REQUIRE_DATA(kGrgClk);
  auto clk = io::readRinexClock(test::dataFile(kGrgClk), scales());
  auto& g05 = clk.satellites.at("G05");
  const auto from = gpst(2020, 6, 25, 10);
  std::erase_if(g05, [&](const io::ClockSample& s) {
    return s.time - from > 0.0 && s.time - from < 100.0;  // 10:00:30 .. 10:01:30 removed
  });
  io::Sp3Data sp3 = cod();
  for (auto& r : sp3.epochs[50].records)
    if (r.sat == "J01") r.clockEvent = true;
  PreciseEphemerisOptions noFallback;
  noFallback.sp3ClockFallback = false;
  const PreciseEphemeris strict({sp3}, {clk}, noFallback);
  const PreciseEphemeris lenient({sp3}, {clk});
  // 10:00:00 -> 10:02:00 is 4 intervals: refused; 10:02:00 -> 10:02:30 fine.
  EXPECT_FALSE(strict.clock("G05", from + 60.0));
  EXPECT_TRUE(strict.clock("G05", from));
  EXPECT_TRUE(strict.clock("G05", from + 135.0));
  const auto noClock = strict.satellitesWithoutClock();
  EXPECT_TRUE(std::find(noClock.begin(), noClock.end(), "J01") != noClock.end());
  EXPECT_TRUE(strict.satellitesWithoutOrbit().size() < strict.satellites().size());
  EXPECT_FALSE(strict.clock("J01", sp3.epochs[10].time));
  EXPECT_EQ(lenient.clockSource("J01"), "sp3");
  EXPECT_EQ(lenient.clockSource("G05"), "clk");
  // SP3 clock event at epoch 50: not interpolated between 49 and 50 (nor 50 and 51), the
  // value at 50 itself is given.
  EXPECT_FALSE(lenient.clock("J01", sp3.epochs[49].time + 150.0));
  EXPECT_FALSE(lenient.clock("J01", sp3.epochs[50].time + 150.0));
  EXPECT_TRUE(lenient.clock("J01", sp3.epochs[50].time));
  EXPECT_TRUE(lenient.clock("J01", sp3.epochs[52].time + 150.0));
  // Satellites of the GRG CLK header absent from the COD SP3 are reported without orbit.
  for (const auto& s : strict.satellitesWithoutOrbit()) EXPECT_FALSE(strict.hasOrbit(s));
}

// One clock file mixing a 30 s satellite and a 300 s one: the gap rule is per satellite.
TEST(PreciseEphemeris, ClockIntervalPerSatellite) {
  io::RinexClockData clk;
  const auto t0 = gpst(2020, 6, 25, 0);
  for (int k = 0; k <= 20; ++k) {
    clk.satellites["G01"].push_back({t0 + 30.0 * k, 1e-6 + 1e-12 * k, std::nullopt, std::nullopt, 0});
    if (k <= 2) clk.satellites["G02"].push_back({t0 + 300.0 * k, 2e-6 + 1e-11 * k, std::nullopt, std::nullopt, 0});
  }
  clk.first = t0;
  clk.last = t0 + 600.0;
  clk.interval_s = 30.0;
  const PreciseEphemeris pe({}, {clk});
  const auto g02 = pe.clock("G02", t0 + 150.0);
  ASSERT_TRUE(g02);
  EXPECT_NEAR(*g02, 2e-6 + 0.5e-11, 1e-20);
  const auto g01 = pe.clock("G01", t0 + 45.0);
  ASSERT_TRUE(g01);
  EXPECT_NEAR(*g01, 1e-6 + 1.5e-12, 1e-20);
  EXPECT_FALSE(pe.hasOrbit("G01"));
  EXPECT_EQ(pe.clockSource("G02"), "clk");
}

}  // namespace michi::obs
