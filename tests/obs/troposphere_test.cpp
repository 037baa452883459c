#include "obs/troposphere.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_data.hpp"

namespace michi::obs {
namespace {

constexpr double kDeg = M_PI / 180.0;

// IERS GPT.F test case, header revised 2011-10-18 (troposphere/README.md; xanthospap/iers2010
// fortran_impl/test_gpt.f): MJD 55055, phi 0.6708665767 rad, lambda -1.393397187 rad, h 812.546 m.
TEST(Troposphere, GptIersTestCase) {
  const GptResult r = gpt(55055.0, 0.6708665767, -1.393397187, 812.546);
  EXPECT_NEAR(r.pressure_hPa, 918.0710638757363995, 1e-9);
  EXPECT_NEAR(r.temperature_C, 19.31914181012882992, 1e-9);
  EXPECT_NEAR(r.undulation_m, -42.19185643717770517, 1e-9);
}

// Orekit GlobalPressureTemperatureTest values, produced with TU Wien's gpt.m (troposphere/
// README.md: 2019-01-09 0h = MJD 58492.0 in the GPT.F day count). Orekit prints 4 decimals at
// Toulouse and 2 at Pic du Midi.
TEST(Troposphere, GptTuWienValues) {
  const GptResult toulouse = gpt(58492.0, 43.59 * kDeg, 1.49 * kDeg, 140.0);
  EXPECT_NEAR(toulouse.temperature_C, 7.3311, 1e-4);
  EXPECT_NEAR(toulouse.pressure_hPa, 1010.2749, 1e-4);
  const GptResult pic = gpt(58492.0, 42.94 * kDeg, 0.14 * kDeg, 2877.0);
  EXPECT_NEAR(pic.temperature_C, -9.88, 1e-3);
  EXPECT_NEAR(pic.pressure_hPa, 723.33, 0.01);
}

// IERS GMF.F test case (header of GMF.F; troposphere/README.md): MJD 55055, phi 0.6708665767,
// lambda -1.393397187, h 844.715 m, zenith distance 1.278564131 rad.
TEST(Troposphere, GmfIersTestCase) {
  const GmfResult m = gmf(55055.0, 0.6708665767, -1.393397187, 844.715, M_PI / 2 - 1.278564131);
  EXPECT_NEAR(m.hydrostatic, 3.425245519339138678, 1e-12);
  EXPECT_NEAR(m.wet, 3.449589116182419257, 1e-12);
}

// Southern hemisphere (psi = pi and the southern c10h/c11h): check values in the header of
// troposphere/gmf_coefficients.txt, evaluated independently by its author from GMF.F's formulas
// (not a published test). Orekit's variant would differ by ~0.024 in mh here.
TEST(Troposphere, GmfSouthernHemisphere) {
  const GmfResult a = gmf(55055.0, -33.0 * kDeg, 150.0 * kDeg, 100.0, 5.0 * kDeg);
  EXPECT_NEAR(a.hydrostatic, 10.131765647480, 1e-9);
  EXPECT_NEAR(a.wet, 10.834751612255, 1e-9);
  const GmfResult b = gmf(55237.0, -33.0 * kDeg, 150.0 * kDeg, 100.0, 5.0 * kDeg);
  EXPECT_NEAR(b.hydrostatic, 10.108043172110, 1e-9);
  EXPECT_NEAR(b.wet, 10.772541852830, 1e-9);
}

TEST(Troposphere, MappingFunctionsAtZenith) {
  // The continued fraction is normalised to 1 at zenith; the height term vanishes there too.
  const GmfResult m = gmf(58000.0, 0.3, 2.0, 1500.0, M_PI / 2);
  EXPECT_NEAR(m.hydrostatic, 1.0, 1e-12);
  EXPECT_NEAR(m.wet, 1.0, 1e-12);
}

// Saastamoinen/Davis: hand value 0.0022768 * 1013.25 / 1 at phi = 45 deg, h = 0, and the check
// value of troposphere/saastamoinen_zhd.txt at the GPT test point.
TEST(Troposphere, SaastamoinenZhd) {
  EXPECT_NEAR(saastamoinenZhd(1013.25, 45.0 * kDeg, 0.0), 2.3069676, 1e-7);
  EXPECT_NEAR(saastamoinenZhd(918.0710638757364, 0.6708665767, 812.546), 2.092003712897, 1e-11);
}

// Chen & Herring with C = 0.0032: 1/(sin e tan e + C), values by an independent Python
// evaluation (math.sin/math.tan).
TEST(Troposphere, GradientMapping) {
  EXPECT_NEAR(gradientMapping(30.0 * kDeg), 3.426122617084943, 1e-12);
  EXPECT_NEAR(gradientMapping(10.0 * kDeg), 29.56930048229672, 1e-10);
  EXPECT_NEAR(gradientMapping(5.0 * kDeg), 92.3775628453474, 1e-9);
  EXPECT_NEAR(gradientMapping(30.0 * kDeg, 0.0031), 1.0 / (0.5 * std::tan(30.0 * kDeg) + 0.0031),
              1e-12);
}

// ---- The embedded tables against the shipped files --------------------------------------------
// The files are read here and the models re-evaluated with GPT.F's own recursion (in x, y, z =
// cos phi cos lambda, cos phi sin lambda, sin phi), which the library does not use.

std::vector<std::vector<double>> readTable(const std::string& path, int columns) {
  std::ifstream in(path);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    int i, n, m;
    ss >> i >> n >> m;
    std::vector<double> v(columns);
    for (double& x : v) ss >> x;
    rows.push_back(v);
  }
  return rows;
}

struct VW {
  std::array<double, 55> v{}, w{};
};

VW gptRecursion(double lat, double lon) {
  const double x = std::cos(lat) * std::cos(lon), y = std::cos(lat) * std::sin(lon),
               z = std::sin(lat);
  double V[11][11] = {}, W[11][11] = {};
  V[0][0] = 1.0;
  V[1][0] = z;
  for (int n = 2; n <= 9; ++n)
    V[n][0] = ((2 * n - 1) * z * V[n - 1][0] - (n - 1) * V[n - 2][0]) / n;
  for (int m = 1; m <= 9; ++m) {
    V[m][m] = (2 * m - 1) * (x * V[m - 1][m - 1] - y * W[m - 1][m - 1]);
    W[m][m] = (2 * m - 1) * (x * W[m - 1][m - 1] + y * V[m - 1][m - 1]);
    if (m < 9) {
      V[m + 1][m] = (2 * m + 1) * z * V[m][m];
      W[m + 1][m] = (2 * m + 1) * z * W[m][m];
    }
    for (int n = m + 2; n <= 9; ++n) {
      V[n][m] = ((2 * n - 1) * z * V[n - 1][m] - (n + m - 1) * V[n - 2][m]) / (n - m);
      W[n][m] = ((2 * n - 1) * z * W[n - 1][m] - (n + m - 1) * W[n - 2][m]) / (n - m);
    }
  }
  VW r;
  for (int n = 0; n <= 9; ++n)
    for (int m = 0; m <= n; ++m) {
      r.v[n * (n + 1) / 2 + m] = V[n][m];
      r.w[n * (n + 1) / 2 + m] = W[n][m];
    }
  return r;
}

double sum(const VW& h, const std::vector<std::vector<double>>& t, int a, int b) {
  double s = 0.0;
  for (int i = 0; i < 55; ++i) s += t[i][a] * h.v[i] + t[i][b] * h.w[i];
  return s;
}

TEST(Troposphere, TablesMatchShippedFiles) {
  MICHI_REQUIRE_DATA("troposphere/gpt_coefficients.txt");
  MICHI_REQUIRE_DATA("troposphere/gmf_coefficients.txt");
  const auto g = readTable(test::dataFile("troposphere/gpt_coefficients.txt").string(), 10);
  const auto f = readTable(test::dataFile("troposphere/gmf_coefficients.txt").string(), 8);
  ASSERT_EQ(g.size(), 55u);
  ASSERT_EQ(f.size(), 55u);
  const double mjd = 59000.3;
  const double c = std::cos(2 * M_PI * (mjd - 44266.0) / 365.25);
  for (double latDeg = -85.0; latDeg <= 85.0; latDeg += 17.0) {
    for (double lonDeg = -175.0; lonDeg <= 180.0; lonDeg += 35.0) {
      const double lat = latDeg * kDeg, lon = lonDeg * kDeg;
      const VW h = gptRecursion(lat, lon);
      const double n = sum(h, g, 0, 1);
      const double p0 = sum(h, g, 2, 3) + c * sum(h, g, 4, 5);
      const double t0 = sum(h, g, 6, 7) + c * sum(h, g, 8, 9);
      const double hgt = 300.0;
      const GptResult r = gpt(mjd, lat, lon, hgt);
      EXPECT_NEAR(r.undulation_m, n, 1e-9);
      EXPECT_NEAR(r.pressure_hPa, p0 * std::pow(1.0 - 0.0000226 * (hgt - n), 5.225), 1e-8);
      EXPECT_NEAR(r.temperature_C, t0 - 0.0065 * (hgt - n), 1e-9);
      // GMF: the 'a' coefficients enter mh/mw at 1/sin e; compare at 90 - 0 deg via a 10 deg
      // elevation where d(mh)/d(ah) ~ 30: 1e-12 in ah -> 3e-11 in mh.
      const double ah = 1e-5 * (sum(h, f, 0, 1) + c * sum(h, f, 2, 3));
      const double aw = 1e-5 * (sum(h, f, 4, 5) + c * sum(h, f, 6, 7));
      const double e = 10.0 * kDeg, se = std::sin(e);
      auto cf = [se](double a, double b, double cc) {
        return (1.0 + a / (1.0 + b / (1.0 + cc))) / (se + a / (se + b / (se + cc)));
      };
      const double psi = lat < 0 ? M_PI : 0.0;
      const double c10 = lat < 0 ? 0.002 : 0.001, c11 = lat < 0 ? 0.007 : 0.005;
      const double ch =
          0.062 + ((std::cos(2 * M_PI * (mjd - 44266.0) / 365.25 + psi) + 1) * c11 / 2 + c10) *
                      (1 - std::cos(lat));
      const double mh = cf(ah, 0.0029, ch) + (1 / se - cf(2.53e-5, 5.49e-3, 1.14e-3)) * 0.3;
      const GmfResult m = gmf(mjd, lat, lon, hgt, e);
      EXPECT_NEAR(m.hydrostatic, mh, 1e-10);
      EXPECT_NEAR(m.wet, cf(aw, 0.00146, 0.04391), 1e-10);
    }
  }
}

}  // namespace
}  // namespace michi::obs

namespace michi::obs {

// The split API and gmf()'s per-thread cache give the very same numbers as the one-call form,
// also when stations and epochs alternate (the cache must never answer for another key).
TEST(Gmf, SplitAndCachedFormsAreBitIdentical) {
  const double st[3][3] = {{0.9604, 0.1475, 30.0}, {-0.58, 2.6, 100.0}, {0.9604, 0.1475, 30.001}};
  for (int k = 0; k < 60; ++k) {
    const double* s = st[k % 3];
    const double mjd = 59025.0 + 0.01 * (k / 6);
    const double e = (5.0 + 1.4 * k) * M_PI / 180.0;
    const GmfResult a = gmf(mjd, s[0], s[1], s[2], e);
    const GmfResult b = gmfMapping(gmfCoefficients(mjd, s[0], s[1], s[2]), e);
    EXPECT_EQ(a.hydrostatic, b.hydrostatic) << k;
    EXPECT_EQ(a.wet, b.wet) << k;
  }
}

}  // namespace michi::obs
