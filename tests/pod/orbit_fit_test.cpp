// michi fit on real precise orbits (WUM MGEX final, 2019-097) and in a closed loop.
#include "pod/orbit_fit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>

#include "core/config.hpp"
#include "io/eop_file.hpp"
#include "pod/fit_campaign.hpp"
#include "pod/overlaps.hpp"
#include "pod/fit_support.hpp"
#include "support/real_environment.hpp"

namespace michi::pod {

namespace {

using test_support::factory;
using test_support::kWum097;


}  // namespace

TEST(OrbitFit, RealGpsDayFitsAtTheCentimetreLevel) {
  MICHI_REQUIRE_ENVIRONMENT();
  MICHI_REQUIRE_DATA(kWum097);
  FitRequest req;
  req.files.push_back(io::readSp3(test::dataFile(kWum097), *test::realTimeScales()));
  req.sats = {"G01", "G12", "G25"};  // IIF, IIR-M, IIF
  const auto arcs = fitDays(req, factory(), test::realEnvironment());
  ASSERT_EQ(arcs.size(), 1u);
  for (const auto& r : arcs[0].satellites) {
    ASSERT_TRUE(r.fitted) << r.sat << ": " << r.skipReason;
    // Arnold et al. (2015): ECOM2 fits to CODE orbits reach ~1-3 cm; a wrong force model or
    // frame (e.g. no sub-daily EOP, wrong tides) shows as decimetres.
    EXPECT_LT(r.rms3d_m, 0.05) << r.sat;
    EXPECT_EQ(r.used, 96u) << r.sat;
    EXPECT_EQ(r.parameters.size(), 6u + 7u) << r.sat;  // x0 + ECOM2 (D0 Y0 B0 B1C B1S D2C D2S)
  }
}

TEST(OrbitFit, TooFewPositionsSkipWithReason) {
  MICHI_REQUIRE_ENVIRONMENT();
  MICHI_REQUIRE_DATA(kWum097);
  auto sp3 = io::readSp3(test::dataFile(kWum097), *test::realTimeScales());
  for (std::size_t i = 10; i < sp3.epochs.size(); ++i)  // G01 only in the first 10 epochs
    std::erase_if(sp3.epochs[i].records, [](const auto& r) { return r.sat == "G01"; });
  FitRequest req;
  req.files.push_back(std::move(sp3));
  req.sats = {"G01", "G02"};
  const auto arcs = fitDays(req, factory(), test::realEnvironment());
  ASSERT_EQ(arcs[0].satellites.size(), 2u);
  EXPECT_FALSE(arcs[0].satellites[0].fitted);
  EXPECT_NE(arcs[0].satellites[0].skipReason.find("only 10 precise positions"), std::string::npos)
      << arcs[0].satellites[0].skipReason;
  EXPECT_TRUE(arcs[0].satellites[1].fitted) << arcs[0].satellites[1].skipReason;
}

TEST(OrbitFit, ClosedLoopRecoversTheOrbitAndEcom2Parameters) {
  // Simulate: propagate G01's fitted model with ECOM2 D0 = -100 nm/s^2 (a typical value),
  // sample every 15 min, start the fit from D0 = 0: the fit must return D0 and the positions.
  MICHI_REQUIRE_ENVIRONMENT();
  MICHI_REQUIRE_DATA(kWum097);
  const test_support::ClosedLoop loop = test_support::simulateEcom2("G01", -100e-9);
  const auto& [start, end, simulated] = loop;
  SatelliteDynamics dyn = factory().make("G01", start, end, "ecom2");
  const Eigen::Index d0 = test_support::parameterIndex(dyn.forces, "ECOM2.D0");
  ASSERT_GE(d0, 0);
  const OrbitFitResult r =
      fitOrbit("G01", simulated, dyn, test::realEnvironment(), start, end, OrbitFitOptions{});
  ASSERT_TRUE(r.fitted) << r.skipReason;
  EXPECT_LT(r.rms3d_m, 1e-4);  // noise-free simulation: the model reproduces itself
  EXPECT_NEAR(dyn.forces.parameter(d0).value, -100e-9, 1e-12);
}

}  // namespace michi::pod

namespace michi::pod {

TEST(OrbitFit, EclipsingSatelliteIsToleranceIndependent) {
  // G08 (IIF) on 2019-097: |beta| 1.7 deg, two shadow crossings of ~60 min. With the shadow
  // boundaries located by root finding, tightening rtol 10x moves the 30 h orbit < 1 mm.
  MICHI_REQUIRE_ENVIRONMENT();
  MICHI_REQUIRE_DATA(kWum097);
  const auto sp3 = io::readSp3(test::dataFile(kWum097), *test::realTimeScales());
  const auto start = sp3.epochs.front().time - 3 * 3600.0, end = start + 30 * 3600.0;
  const auto orbits = preciseOrbitsInGcrs({&sp3}, test::realEnvironment(), start, end);
  const auto& s = orbits.samples.at("G08");
  SatelliteDynamics dyn = factory().make("G08", start, end, "ecom2");
  for (Eigen::Index i = 0; i < dyn.forces.parameterCount(); ++i)
    if (dyn.forces.parameter(i).name.find("D0") != std::string::npos)
      dyn.forces.parameter(i).value = -100e-9;  // a realistic SRP so the shadow matters
  auto propagate = [&](double rtol) {
    orbit::PropagationOptions o;
    o.rtol = rtol;
    orbit::Propagator prop(dyn.forces, test::realEnvironment(), o);
    prop.setAttitude(attitudeFunction(dyn));
    const Eigen::Vector3d v0 = (s[49].position - s[47].position) / 1800.0;
    orbit::PropagationStats stats;
    auto traj = prop.propagate({s[48].epoch, s[48].position, v0, 1633.0, "G08"}, start, end, &stats);
    EXPECT_GE(stats.rootsFound, 4) << "shadow entries and exits";
    return traj;
  };
  const auto a = propagate(5e-14), b = propagate(5e-15);
  double worst = 0.0;
  for (time::Epoch t = start; !(end < t); t += 300.0)
    worst = std::max(worst, (a.at(t, false).position - b.at(t, false).position).norm());
  std::printf("[measured] G08 eclipsing, rtol 5e-14 vs 5e-15 over 30 h: %.3e m\n", worst);
  EXPECT_LT(worst, 1e-3);
}

}  // namespace michi::pod

namespace michi::pod {

namespace {

struct RadialFit {
  std::vector<double> rms3d_m, constRadial_mps2;
};

// 24 h ECOM2 fits of sats on WUM 2019-097 with a constant radial term estimated, under the
// dynamics of the default configuration changed by `change`.
RadialFit fitWithConstantRadial(const std::vector<std::string>& sats,
                                const std::function<void(DynamicsOptions&)>& change) {
  DynamicsOptions o = DynamicsOptions::fromConfig(Config::defaults(), test::dataDir());
  o.constantRadial = true;
  change(o);
  const DynamicsFactory f(o, test::dataDir(), test::realEnvironment());
  FitRequest req;
  req.files.push_back(io::readSp3(test::dataFile(kWum097), *test::realTimeScales()));
  req.sats = sats;
  RadialFit out;
  // The arcs are held in a variable: a range-for over a member of a temporary's element reads
  // freed memory (found by the suite under ASan, docs/hardening.md).
  const auto arcs = fitDays(req, f, test::realEnvironment());
  for (const auto& r : arcs[0].satellites) {
    EXPECT_TRUE(r.fitted) << r.sat << ": " << r.skipReason;
    out.rms3d_m.push_back(r.rms3d_m);
    for (const auto& p : r.parameters)
      if (p.name == "CONST.R.0") out.constRadial_mps2.push_back(p.value);
  }
  return out;
}

}  // namespace

// Issue 12 (GPS): an independent model without antenna thrust and Earth radiation needs a
// constant radial acceleration of 1.0-2.2 nm/s^2 per satellite to fit the MGEX orbits. michi
// without both must find the same; with the thrust and the Earth radiation on the whole box-wing
// (panels and re-emission: dynamics.earth_radiation_surfaces boxwing) most of it is modelled,
// with the +Z face alone (earth_facing_plate) about 1 nm/s^2 is left (docs/gps-force-model.md;
// 2019-097, measured: plate 1.08-1.39, box-wing 0.35-0.55 nm/s^2 left; 3D RMS 0.76-1.57 cm).
TEST(OrbitFit, RadialModelsTakeUpTheConstantRadialAcceleration) {
  MICHI_REQUIRE_ENVIRONMENT();
  MICHI_REQUIRE_DATA(kWum097);
  const std::vector<std::string> sats = {"G01", "G02", "G12", "G13"};  // IIF, IIR-B, IIR-M, IIR-A
  const auto none = fitWithConstantRadial(sats, [](DynamicsOptions& o) {
    o.antennaThrust = false;
    o.earthRadiation = false;
  });
  const auto plate = fitWithConstantRadial(
      sats, [](DynamicsOptions& o) { o.earthRadiationSurfaces = "earth_facing_plate"; });
  const auto boxWing = fitWithConstantRadial(sats, [](DynamicsOptions&) {});
  ASSERT_EQ(none.constRadial_mps2.size(), sats.size());
  for (std::size_t i = 0; i < sats.size(); ++i) {
    std::printf("[measured] %s CONST.R.0: none %.2f, plate %.2f, box-wing %.2f nm/s^2; 3D RMS "
                "%.2f cm\n", sats[i].c_str(), 1e9 * none.constRadial_mps2[i],
                1e9 * plate.constRadial_mps2[i], 1e9 * boxWing.constRadial_mps2[i],
                100 * boxWing.rms3d_m[i]);
    EXPECT_GT(none.constRadial_mps2[i], 1.0e-9) << sats[i];
    EXPECT_LT(none.constRadial_mps2[i], 2.2e-9) << sats[i];
    EXPECT_GT(plate.constRadial_mps2[i], 0.6e-9) << sats[i];
    EXPECT_GT(boxWing.constRadial_mps2[i], 0.0) << sats[i];  // still short (IIR/IIF)
    EXPECT_LT(boxWing.constRadial_mps2[i], 0.6 * plate.constRadial_mps2[i]) << sats[i];
  }
  auto rms = boxWing.rms3d_m;
  std::sort(rms.begin(), rms.end());
  EXPECT_LT(0.5 * (rms[1] + rms[2]), 0.012);  // acceptance 4 of issue 12, on one day
}

}  // namespace michi::pod

namespace michi::pod {

// The frame of the analysis centre (fit.estimate_eop, michi fit --estimate-eop): CODE's orbits
// of 2021-210 are in the ITRF of CODE's own EOP, which its ERP file of the same solution gives
// (COM21684.ERP); michi's a priori is the IERS finals. The pole and LOD the fit estimates
// with the orbits must be CODE's minus the finals (the second method: the ERP file itself),
// and the fits must get much closer. Measured 2026-12-22 (32 GPS satellites, ECOM2, 24 h):
// median 3D RMS 1.23 cm with the finals, 0.65 cm with CODE's ERP as data.eop, 0.61 cm with
// the EOP estimated (2 passes); xp -0.116 / yp -0.018 mas against CODE - finals -0.123 /
// -0.046 mas at 12:00.
TEST(OrbitFit, EstimatedEopIsTheAnalysisCentresFrame) {
  constexpr const char* kEph = "sp3/code_mgex_2021_207-211/COM21684.EPH";
  constexpr const char* kErp = "sp3/code_mgex_2021_207-211/COM21684.ERP";
  constexpr const char* kFinals = "eop/finals.all.iau2000.txt";
  MICHI_REQUIRE_ENVIRONMENT();
  MICHI_REQUIRE_DATA(kEph);
  MICHI_REQUIRE_DATA(kErp);
  MICHI_REQUIRE_DATA(kFinals);
  FitRequest req;
  req.files.push_back(io::readSp3(test::dataFile(kEph), *test::realTimeScales()));
  for (const auto& s : req.files[0].header.satellites)
    if (s.id[0] == 'G') req.sats.push_back(s.id);
  req.srp = "ecom2";
  auto median = [](const ArcFit& arc) {
    std::vector<double> v;
    for (const auto& r : arc.satellites)
      if (r.fitted) v.push_back(r.rms3d_m);
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const double plain = median(fitDays(req, test_support::factory(), test::realEnvironment())[0]);
  req.estimateEop = true;
  const auto arcs = fitDays(req, test_support::factory(), test::realEnvironment());
  ASSERT_EQ(arcs.size(), 1u);
  const EopCorrection& e = arcs[0].eop;
  ASSERT_TRUE(e.estimated);
  EXPECT_LE(arcs[0].eopPasses, 3);
  const double withEop = median(arcs[0]);
  EXPECT_LT(withEop, 0.7 * plain) << "finals " << plain << " m, estimated " << withEop << " m";
  // CODE's ERP minus the finals at 2021-07-29 12:00 (MJD 59424.5; the finals linear between
  // their daily values), LOD from the UT1 of both over the day.
  const io::EopData code = io::readEop(test::dataFile(kErp)), finals = io::readEop(test::dataFile(kFinals));
  auto row = [](const io::EopData& d, double mjd) {
    for (const auto& r : d.rows)
      if (std::abs(r.mjdUtc - mjd) < 1e-6) return r;
    ADD_FAILURE() << d.source << ": no row at MJD " << mjd;
    return io::EopRow{};
  };
  const double kMas = io::kMasToRad;
  const io::EopRow c0 = row(code, 59424.0), c5 = row(code, 59424.5), c1 = row(code, 59425.0);
  const io::EopRow f0 = row(finals, 59424.0), f1 = row(finals, 59425.0);
  const double dxp = (c5.xp_rad - (f0.xp_rad + f1.xp_rad) / 2) / kMas;
  const double dyp = (c5.yp_rad - (f0.yp_rad + f1.yp_rad) / 2) / kMas;
  const double dlod_ms = (-(c1.ut1MinusUtc_s - c0.ut1MinusUtc_s) + (f1.ut1MinusUtc_s - f0.ut1MinusUtc_s)) * 1e3;
  EXPECT_NEAR(e.xp_mas, dxp, 0.04) << "CODE - finals " << dxp;
  EXPECT_NEAR(e.yp_mas, dyp, 0.04) << "CODE - finals " << dyp;
  EXPECT_NEAR(e.lod_msPerDay, dlod_ms, 0.01) << "CODE - finals " << dlod_ms;
}

}  // namespace michi::pod

namespace michi::pod {

// Overlaps of arcs with estimated EOP (fit.estimate_eop) are compared in each arc's frame, as
// their SP3 products: the 3D RMS of orbitOverlaps must be the RMS of the ITRS differences of
// the two arcs' fitted SP3 (fittedSp3, each in its own frame) at the same epochs, a second
// computation through the product; and the frame correction must matter (the two days' pole
// estimates differ by ~0.1 mas: millimetres to centimetres at GPS altitude).
TEST(OrbitFit, OverlapsOfEstimatedFramesAreThoseOfTheProducts) {
  constexpr const char* kWum098 = "sp3/wum_2019_097-106/WUM0MGXFIN_20190980000_01D_15M_ORB.SP3";
  constexpr const char* kWum099 = "sp3/wum_2019_097-106/WUM0MGXFIN_20190990000_01D_15M_ORB.SP3";
  MICHI_REQUIRE_ENVIRONMENT();
  MICHI_REQUIRE_DATA(test_support::kWum097);
  MICHI_REQUIRE_DATA(kWum098);
  MICHI_REQUIRE_DATA(kWum099);
  const auto& scales = *test::realTimeScales();
  FitRequest req;
  for (const char* f : {test_support::kWum097, kWum098, kWum099}) req.files.push_back(io::readSp3(test::dataFile(f), scales));
  req.sats = {"G01", "G05", "G12", "G25", "G30", "G31"};
  req.srp = "ecom2";
  req.arc_h = 30.0;
  req.onlyDay = "";
  req.estimateEop = true;
  auto arcs = fitDays(req, test_support::factory(), test::realEnvironment());
  ASSERT_EQ(arcs.size(), 3u);
  arcs.pop_back();  // 097 and 098: the pair 097/098
  ASSERT_TRUE(arcs[0].eop.estimated && arcs[1].eop.estimated);
  const auto& env = test::realEnvironment();
  const auto framed = orbitOverlaps(arcs, 900.0, &env), inGcrs = orbitOverlaps(arcs, 900.0);
  ASSERT_EQ(framed.size(), req.sats.size());
  // The products over the common 6 h at the same 15 min epochs.
  const time::Epoch from = std::max(arcs[0].start, arcs[1].start), to = std::min(arcs[0].end, arcs[1].end);
  io::Sp3Data span;
  span.header = arcs[1].centre->header;
  for (time::Epoch t = from; !(to < t); t += 900.0) {
    io::Sp3Epoch e;
    e.time = t;
    span.epochs.push_back(e);
  }
  const io::Sp3Data a = fittedSp3(arcs[0], span, env), b = fittedSp3(arcs[1], span, env);
  double maxFrameEffect = 0.0;
  for (std::size_t k = 0; k < framed.size(); ++k) {
    const std::string& sat = framed[k].sat;
    double ss = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < span.epochs.size(); ++i)
      for (const auto& ra : a.epochs[i].records)
        for (const auto& rb : b.epochs[i].records)
          if (ra.sat == sat && rb.sat == sat) {
            for (int c = 0; c < 3; ++c) ss += std::pow((*ra.position_m)[c] - (*rb.position_m)[c], 2);
            ++n;
          }
    ASSERT_EQ(n, framed[k].samples) << sat;
    EXPECT_NEAR(framed[k].rms3d_m, std::sqrt(ss / static_cast<double>(n)), 1e-4) << sat;
    maxFrameEffect = std::max(maxFrameEffect, std::abs(framed[k].rms3d_m - inGcrs[k].rms3d_m));
  }
  EXPECT_GT(maxFrameEffect, 1e-4);
}

}  // namespace michi::pod
