#pragma once
// Tropospheric delay models of IERS Conventions 2010 chapter 9 as used by the paper
// (model-reference 5.3): GPT pressure/temperature, GMF mapping functions, Saastamoinen ZHD and
// the Chen & Herring gradient mapping.
//
// Sign convention: the slant tropospheric delay
//   T = mh(e) ZHD + mw(e) ZWD + m_g(e) (G_N cos A + G_E sin A)   (m, positive)
// is ADDED to the modelled range (code and phase alike).
namespace michi::obs {

// GPT, Boehm, Heinkelmann & Schuh (2007), J. Geod. 81:679-683 (IERS GPT.F, revision 2011-10-18).
struct GptResult {
  double pressure_hPa = 0.0;
  double temperature_C = 0.0;
  double undulation_m = 0.0;  // geoid height N (EGM96 degree 9 fit)
};
// mjd: modified Julian date (any scale: a day changes little); lat/lon geodetic (rad, lon east);
// hEllipsoidal_m: ellipsoidal height (GPT takes h - N as the orthometric height).
GptResult gpt(double mjd, double lat_rad, double lon_rad, double hEllipsoidal_m);

// GMF, Boehm, Niell, Tregoning & Schuh (2006), GRL 33 L07304 (IERS GMF.F), with the Niell (1996)
// hydrostatic height correction. hEllipsoidal_m: station height, passed as the ellipsoidal height
// (as PRIDE-PPPAR and GREAT-PVT do; GMF.F's header says "above mean sea level", ~0.0011 in mh at
// 5 deg for a 50 m geoid: troposphere/README.md).
struct GmfResult {
  double hydrostatic = 0.0;
  double wet = 0.0;
};
GmfResult gmf(double mjd, double lat_rad, double lon_rad, double hEllipsoidal_m,
              double elevation_rad);

// The same split in two: the coefficients of a station at an epoch (the degree-9 spherical
// harmonic synthesis: 110 sin/cos and 4 x 55 products) and the continued fractions at one
// elevation. gmf(mjd, lat, lon, h, e) == gmfMapping(gmfCoefficients(mjd, lat, lon, h), e)
// bit for bit. For a caller with many elevations per station and epoch (the network POD); gmf()
// itself keeps the coefficients of its last (mjd, lat, lon, h) per thread, so that the
// satellites of one epoch pay the synthesis once.
struct GmfCoefficients {
  double ah = 0.0, ch = 0.0, aw = 0.0;  // b_h, b_w and c_w are constants
  double hEllipsoidal_m = 0.0;
};
GmfCoefficients gmfCoefficients(double mjd, double lat_rad, double lon_rad, double hEllipsoidal_m);
GmfResult gmfMapping(const GmfCoefficients& c, double elevation_rad);

// Zenith hydrostatic delay (m), Saastamoinen (1972) in the Davis et al. (1985) form
// (model-reference 5.3): ZHD = 0.0022768 P / (1 - 0.00266 cos 2phi - 0.28e-6 h).
double saastamoinenZhd(double pressure_hPa, double lat_rad, double hEllipsoidal_m);

// Chen & Herring (1997) gradient mapping m_g = 1 / (sin e tan e + C), C = 0.0032
// (troposphere/saastamoinen_zhd.txt). The gradient delay is m_g (G_N cos A + G_E sin A).
inline constexpr double kChenHerringC = 0.0032;
double gradientMapping(double elevation_rad, double c = kChenHerringC);

}  // namespace michi::obs
