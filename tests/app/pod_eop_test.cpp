// EOP estimation in michi pod (issue 10, paper Table 5 "EOPs"): a network simulated with the
// IERS finals EOP, processed with an a priori EOP that is the same series with a known error
// (x_p + 10 mas, y_p - 7 mas, LOD + 0.5 ms/day: 31 / 22 / 23 cm at the surface, written as
// an IGS ERP file): the estimated
// corrections must give the error back, within their formal sigmas, and the orbits must match
// the truth as well as with the right EOP. Then the pole continuity with a previous day.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <string>

#include "io/eop_file.hpp"
#include "io/igs_erp_writer.hpp"
#include "support/run_michi.hpp"
#include "support/test_data.hpp"

namespace {

constexpr const char* kPrev = "sp3/esa_2016_043-044/esa18835.sp3";
constexpr const char* kDay = "sp3/esa_2016_043-044/esa18836.sp3";
constexpr const char* kSinex = "sinex/igs20P2131_wocov.snx";
constexpr const char* kFinals = "eop/finals.all.iau2000.txt";  // config data.eop default

constexpr double kMas = 4.848136811095359935899141e-9;  // rad
constexpr double kDxp_mas = 10.0, kDyp_mas = -7.0, kDlod_ms = 0.5;
constexpr double kMjdReference = 57431.5;  // 2016-02-13 12:00 UTC: the middle of the day

std::string data(const char* rel) { return michi::test::dataFile(rel).string(); }

// The finals rows of 2016-02-08..18 with the error, as an IGS ERP file. UT1 - UTC drifts by
// -dLOD per day from the middle of the day, consistently with the LOD error.
void writeWrongEop(const std::filesystem::path& to) {
  const michi::io::EopData finals = michi::io::readEop(michi::test::dataFile(kFinals));
  michi::io::IgsErpFile f;
  f.text = {"finals.all.iau2000 with x_p + 10 mas, y_p - 7 mas, LOD + 0.5 ms/day (test)"};
  for (const auto& r : finals.rows) {
    if (r.mjdUtc < 57426.0 || r.mjdUtc > 57436.0) continue;
    michi::io::IgsErpRecord e;
    e.mjd = r.mjdUtc;
    e.xp_rad = r.xp_rad + kDxp_mas * kMas;
    e.yp_rad = r.yp_rad + kDyp_mas * kMas;
    e.ut1MinusUtc_s = r.ut1MinusUtc_s - kDlod_ms * 1e-3 * (r.mjdUtc - kMjdReference);
    e.lod_s = r.lod_s + kDlod_ms * 1e-3;
    f.records.push_back(e);
  }
  ASSERT_GE(f.records.size(), 10u);
  michi::io::writeIgsErp(to, f);
}

}  // namespace

TEST(CliPod, EstimatedEopGivesTheAprioriErrorBack) {
  MICHI_REQUIRE_DATA(kPrev);
  MICHI_REQUIRE_DATA(kDay);
  MICHI_REQUIRE_DATA(kSinex);
  MICHI_REQUIRE_DATA(kFinals);
  const auto dir = michi::test::tempDir("cli_pod_eop");
  const auto sim = michi::test::runMichi(
      "simulate --truth-sp3 " + data(kPrev) + " " + data(kDay) + " --stations " + data(kSinex) +
      " --sites BADG,BSHM,CORD,HOB2,IRKM,LHAZ,POLV,SAVO,SUTH,TLSE,TOW2,USN7,ZECK --day 2016-044"
      " --interval 300 --systems G --out " + (dir / "sim").string());
  ASSERT_EQ(sim.status, 0) << sim.out;
  writeWrongEop(dir / "wrong.erp");
  {
    std::ofstream c(dir / "wrong_eop.yaml");
    c << "data:\n  eop: " << (dir / "wrong.erp").string() << "\n";
  }
  const auto pod = michi::test::runMichi(
      "pod --day 2016-044 --obs " + (dir / "sim" / "obs").string() + " --apriori " + data(kPrev) +
      " --stations " + data(kSinex) + " --systems G --reference-sp3 " + data(kDay) +
      " --config " + (dir / "wrong_eop.yaml").string() + " --out " + (dir / "pod").string());
  ASSERT_EQ(pod.status, 0) << pod.out;
  std::ifstream in(dir / "pod" / "pod.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  const auto& e = j["eop"];
  ASSERT_TRUE(e["estimated"].get<bool>());
  const auto& c = e["corrections"];
  const auto& s = e["sigmas"];
  // The correction is minus the error, within 3 formal sigmas (at least 0.3 mas / 0.02 ms/day).
  // The sigmas must be small enough to make the check meaningful: 13 stations with float
  // ambiguities give about 1 mas and 0.04 ms/day with datum nnr, 0.25 mas for the pole with
  // nnt+nnr (measured 2026-12-21), so the error is 7-40 sigma.
  auto expectNear = [&](const char* key, double want, double floor, double maxSigma) {
    const double got = c[key].get<double>(), sig = s[key].get<double>();
    EXPECT_NEAR(got, want, std::max(3.0 * sig, floor)) << key << " sigma " << sig;
    EXPECT_LT(sig, maxSigma) << key;
    EXPECT_GT(sig, 0.0) << key;
  };
  expectNear("xp_mas", -kDxp_mas, 0.3, 1.5);
  expectNear("yp_mas", -kDyp_mas, 0.3, 1.5);
  expectNear("lod_ms_per_day", -kDlod_ms, 0.02, 0.06);
  // The ERP product: the a priori plus the corrections, i.e. close to the finals again.
  const auto erp = michi::io::readIgsErpFile(dir / "pod" / "products" / "MIC0OPSFIN_20160440000_01D_01D_ERP.ERP");
  ASSERT_EQ(erp.records.size(), 1u);
  const michi::io::EopData finals = michi::io::readEop(michi::test::dataFile(kFinals));
  double xp = 0.0, yp = 0.0;  // the finals at the middle of the day (mean of the two days)
  for (const auto& r : finals.rows)
    if (r.mjdUtc == 57431.0 || r.mjdUtc == 57432.0) {
      xp += r.xp_rad / 2;
      yp += r.yp_rad / 2;
    }
  EXPECT_NEAR(erp.records[0].mjd, kMjdReference, 1e-3);
  // (The finals are the mean of two days, the ERP record is at the middle of the day: 1 mas at
  // least; the injected error is 10 mas.)
  EXPECT_NEAR(erp.records[0].xp_rad / kMas, xp / kMas, std::max(3.0 * s["xp_mas"].get<double>(), 1.0));
  EXPECT_NEAR(erp.records[0].yp_rad / kMas, yp / kMas, std::max(3.0 * s["yp_mas"].get<double>(), 1.0));
  // Orbits in the ITRF of the estimated EOP: as close to the truth as the test of the right EOP
  // (CliPod.SimulatedNetworkAgainstTruth: < 20 cm median).
  EXPECT_LT(j["validation"]["orbits"]["per_system"]["GPS"]["median_rms_3d_m"].get<double>(), 0.20);
  EXPECT_EQ(e["reference"], "2016-02-13T12:00:00.000");  // the middle of the 24 h arc
  EXPECT_FALSE(e.contains("join"));

  // The pole continuity (pod.eop_continuity_sigma_mas): a previous day whose pole correction,
  // carried to 00:00 of this day, is x_p -8, y_p +9 mas (2 mas from the truth's -10 / +7), held
  // with 0.01 mas: the day's pole at 00:00 must take those values, whatever its data say.
  // (--previous also reports the overlap with the previous products: the first run's stand in.)
  std::filesystem::create_directories(dir / "prev");
  std::filesystem::copy(dir / "pod" / "products", dir / "prev" / "products", std::filesystem::copy_options::recursive);
  {
    nlohmann::json prev;
    prev["eop"] = {{"estimated", true}, {"reference", "2016-02-12T12:00:00.000"},
                   {"corrections", {{"xp_mas", -8.5}, {"yp_mas", 9.2}, {"xp_rate_mas_per_day", 1.0},
                                    {"yp_rate_mas_per_day", -0.4}, {"lod_ms_per_day", -0.5}}}};
    std::ofstream(dir / "prev" / "pod.json") << prev.dump(2);
    std::ofstream c(dir / "join.yaml");
    c << "data:\n  eop: " << (dir / "wrong.erp").string() << "\npod:\n  eop_continuity_sigma_mas: 0.01\n";
  }
  const auto joined = michi::test::runMichi(
      "pod --day 2016-044 --obs " + (dir / "sim" / "obs").string() + " --apriori " + data(kPrev) +
      " --stations " + data(kSinex) + " --systems G --previous " + (dir / "prev").string() +
      " --config " + (dir / "join.yaml").string() + " --out " + (dir / "pod-join").string());
  ASSERT_EQ(joined.status, 0) << joined.out;
  std::ifstream inJ(dir / "pod-join" / "pod.json");
  const nlohmann::json jj = nlohmann::json::parse(inJ);
  ASSERT_TRUE(jj["eop"].contains("join")) << jj["eop"];
  const auto& join = jj["eop"]["join"];
  EXPECT_EQ(join["at"], "2016-02-13T00:00:00");
  EXPECT_NEAR(join["previous_xp_mas"].get<double>(), -8.0, 1e-9);
  EXPECT_NEAR(join["previous_yp_mas"].get<double>(), 9.0, 1e-9);
  EXPECT_NEAR(join["xp_mas"].get<double>(), -8.0, 0.05);
  EXPECT_NEAR(join["yp_mas"].get<double>(), 9.0, 0.05);
  // ... and the same from the day's corrections (offset + rate x -0.5 day).
  const auto& cj = jj["eop"]["corrections"];
  EXPECT_NEAR(cj["xp_mas"].get<double>() - 0.5 * cj["xp_rate_mas_per_day"].get<double>(), -8.0, 0.05);
  EXPECT_NEAR(cj["yp_mas"].get<double>() - 0.5 * cj["yp_rate_mas_per_day"].get<double>(), 9.0, 0.05);
}

// Empirical accelerations (dynamics.empirical_interval_h: 12, paper Table 5): two 12 h pieces
// over the day in the estimation, and in the fit of the a priori orbit the pieces of its own
// samples (the fit of the previous day's product once had a piece without samples: every
// satellite failed, "EMP.R.2 has no observations"). Every satellite must be used. Free
// empirical accelerations on a small network lose the origin (measured: 2.6 m on these 8
// stations; 7 cm and stations 14 cm north on the 133-station network): they are constrained
// here, to 1 nm/s^2, and the orbits must stay near those without them: 8 stations at 10 min
// are a weak network, 0.67 m without empirical accelerations and 0.81 m with them (measured
// 2026-12-21); a failed fit or a lost origin gives metres.
TEST(CliPod, EmpiricalAccelerationsOverTheDay) {
  MICHI_REQUIRE_DATA(kPrev);
  MICHI_REQUIRE_DATA(kDay);
  MICHI_REQUIRE_DATA(kSinex);
  const auto dir = michi::test::tempDir("cli_pod_emp");
  const auto sim = michi::test::runMichi(
      "simulate --truth-sp3 " + data(kPrev) + " " + data(kDay) + " --stations " + data(kSinex) +
      " --sites BADG,CORD,HOB2,LHAZ,POLV,SUTH,TLSE,USN7 --day 2016-044 --interval 600 --systems G"
      " --out " + (dir / "sim").string());
  ASSERT_EQ(sim.status, 0) << sim.out;
  {
    std::ofstream c(dir / "emp.yaml");
    c << "dynamics:\n  empirical_interval_h: 12\npod:\n  interval_s: 600\n"
         "  parameter_sigmas: [\"EMP.*=1e-9\", \"J*:ECOM2.*=0\", \"ECOM2.D2*=3e-10\", \"ECOM2.B1*=3e-10\"]\n";
  }
  const auto pod = michi::test::runMichi(
      "pod --day 2016-044 --obs " + (dir / "sim" / "obs").string() + " --apriori " + data(kPrev) +
      " --stations " + data(kSinex) + " --systems G --reference-sp3 " + data(kDay) +
      " --config " + (dir / "emp.yaml").string() + " --out " + (dir / "pod").string());
  ASSERT_EQ(pod.status, 0) << pod.out;
  std::ifstream in(dir / "pod" / "pod.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  int used = 0, withEmp = 0;
  for (const auto& s : j["satellites"]) {
    used += s["used"].get<bool>();
    withEmp += s["force_parameters"].contains("EMP.A.1") && !s["force_parameters"].contains("EMP.A.2");
  }
  EXPECT_GE(used, 29) << pod.out;
  EXPECT_EQ(withEmp, used);  // two pieces, no third
  EXPECT_LT(j["validation"]["orbits"]["per_system"]["GPS"]["median_rms_3d_m"].get<double>(), 1.2);
}

// No satellite with an a priori orbit: a clear error naming the a priori file.
TEST(CliPod, AprioriOfAnotherDayIsAClearError) {
  constexpr const char* kOther = "sp3/igs_2010_182-183/igs15904.sp3";
  MICHI_REQUIRE_DATA(kOther);
  MICHI_REQUIRE_DATA(kSinex);
  const auto dir = michi::test::tempDir("cli_pod_other_day");
  const auto sim = michi::test::runMichi(
      "simulate --truth-sp3 " + data(kPrev) + " " + data(kDay) + " --stations " + data(kSinex) +
      " --sites BADG,CORD,HOB2 --day 2016-044 --interval 900 --span 2h --systems G --out " +
      (dir / "sim").string());
  ASSERT_EQ(sim.status, 0) << sim.out;
  const auto pod = michi::test::runMichi("pod --day 2016-044 --obs " + (dir / "sim" / "obs").string() +
                                         " --apriori " + data(kOther) + " --systems G --out " +
                                         (dir / "pod").string());
  EXPECT_NE(pod.status, 0);
  EXPECT_NE(pod.out.find("igs15904.sp3"), std::string::npos) << pod.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "pod" / "products" / "MIC0OPSFIN_20160440000_01D_05M_ORB.SP3"));
}
