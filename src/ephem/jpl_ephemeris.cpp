#include "ephem/jpl_ephemeris.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>

#include "core/error.hpp"
#include "time/calendar.hpp"

namespace michi::ephem {

namespace {

using io::JplSeries;
constexpr double kSecondsPerDay = 86400.0;

// The barycentric series of a body (Earth and Moon are derived from EMB and the geocentric Moon).
JplSeries seriesOf(Body b) {
  switch (b) {
    case Body::Mercury: return JplSeries::Mercury;
    case Body::Venus: return JplSeries::Venus;
    case Body::Mars: return JplSeries::Mars;
    case Body::Jupiter: return JplSeries::Jupiter;
    case Body::Saturn: return JplSeries::Saturn;
    case Body::Uranus: return JplSeries::Uranus;
    case Body::Neptune: return JplSeries::Neptune;
    case Body::Pluto: return JplSeries::Pluto;
    case Body::Sun: return JplSeries::Sun;
    case Body::Moon: return JplSeries::Moon;
    case Body::Earth: return JplSeries::EarthMoonBarycenter;
  }
  return JplSeries::Sun;
}

// Header constant names of the GMs (DE405..DE440 naming).
std::string_view gmName(Body b) {
  switch (b) {
    case Body::Mercury: return "GM1";
    case Body::Venus: return "GM2";
    case Body::Mars: return "GM4";
    case Body::Jupiter: return "GM5";
    case Body::Saturn: return "GM6";
    case Body::Uranus: return "GM7";
    case Body::Neptune: return "GM8";
    case Body::Pluto: return "GM9";
    case Body::Sun: return "GMS";
    case Body::Earth:
    case Body::Moon: return "GMB";
  }
  return "";
}

std::string jdText(double jd) { return fmt::format("{:.6f}", jd); }

std::string dateText(double jd) {
  int y, m, d;
  time::dateOfMjd(static_cast<std::int64_t>(std::floor(jd - 2400000.5)), y, m, d);
  return fmt::format("{}-{:02d}-{:02d}", y, m, d);
}

}  // namespace

JplEphemeris::JplEphemeris(io::JplDeData data) : data_(std::move(data)) {
  const auto& h = data_.header;
  for (JplSeries s : {JplSeries::Mercury, JplSeries::Venus, JplSeries::EarthMoonBarycenter,
                      JplSeries::Mars, JplSeries::Jupiter, JplSeries::Saturn, JplSeries::Uranus,
                      JplSeries::Neptune, JplSeries::Pluto, JplSeries::Moon, JplSeries::Sun}) {
    const auto& l = h.layout(s);
    if (!l.present())
      throw InputError(data_.source, 0,
                       fmt::format("JPL DE file has no {} series", io::jplSeriesName(s)));
  }
  if (data_.records() == 0) throw InputError(data_.source, 0, "JPL DE file has no data records");
  for (std::size_t i = 0; i < io::kJplSeriesCount; ++i) {
    const auto& l = h.series[i];
    if (!l.present()) continue;
    const double len = h.stepDays / l.subintervals;
    eval_[i] = {l.offset, l.coefficients, l.subintervals, len, 1.0 / len};
  }
  invStep_ = 1.0 / h.stepDays;
  moonToEarth_ = 1.0 / (1.0 + h.emrat);
}

JplEphemeris JplEphemeris::fromFile(const std::filesystem::path& path) {
  return JplEphemeris(io::readJplDe(path));
}

bool JplEphemeris::covers(double jd1, double jd2) const {
  const double t = (jd1 - firstJd()) + jd2;  // days from the start; exact for close jd1
  return t >= 0.0 && t <= lastJd() - firstJd();
}

void JplEphemeris::outOfSpan(double jd1, double jd2) const {
  throw OutOfSpanError(fmt::format(
      "TDB JD {} ({}) is outside the JPL DE{} ephemeris {}, which covers TDB JD {} .. {} "
      "({} .. {})",
      jdText(jd1 + jd2), dateText(jd1 + jd2), denum(), data_.source, jdText(firstJd()),
      jdText(lastJd()), dateText(firstJd()), dateText(lastJd())));
}

JplEphemeris::Where JplEphemeris::locate(double jd1, double jd2) const {
  const auto& h = data_.header;
  const double t = (jd1 - h.startJd) + jd2;  // exact difference for jd1 near the file's dates
  if (!(t >= 0.0 && t <= h.endJd - h.startJd)) outOfSpan(jd1, jd2);
  const std::size_t nRec = data_.records();
  auto rec = static_cast<std::size_t>(t * invStep_);
  if (rec >= nRec) rec = nRec - 1;  // the final instant belongs to the last record
  return {data_.coefficients.data() + rec * h.recordDoubles,
          t - static_cast<double>(rec) * h.stepDays};
}

// Chebyshev evaluation as in testeph.f (INTERP): the record holds, per sub-interval, n
// coefficients for each component; x in [-1, 1] over the sub-interval. The derivative uses
// T'_k = 2 T_{k-1} + 2x T'_{k-1} - T'_{k-2}, scaled by dx/dt = 2 / (sub-interval length).
template <bool kVelocity>
JplEphemeris::Sample JplEphemeris::evaluate(JplSeries s, const Where& w) const {
  const SeriesEval& l = eval_[static_cast<std::size_t>(s)];
  auto sub = static_cast<int>(w.tRecord * l.invSubLength);  // tRecord may be -1 ulp: gives 0
  if (sub >= l.subintervals) sub = l.subintervals - 1;
  if (sub < 0) sub = 0;
  const double x = 2.0 * (w.tRecord - sub * l.subLength) * l.invSubLength - 1.0;

  // One pass over k for the three components: the recurrences for T_k and T'_k are serial
  // chains, and the six sums ride along as independent chains (about 4x faster than a
  // polynomial per component). Ascending summation costs < 1e-15 relative, i.e. micrometres.
  const int n = l.coefficients;
  const double* cx = w.record + l.offset + static_cast<std::size_t>(3 * n * sub);
  const double* cy = cx + n;
  const double* cz = cy + n;
  const double twoX = 2.0 * x;
  double tPrev = 1.0, tCur = x;        // T_0, T_1
  double dPrev = 0.0, dCur = 1.0;      // T'_0, T'_1
  double px = cx[0], py = cy[0], pz = cz[0];
  double vx = 0.0, vy = 0.0, vz = 0.0;
  if (n > 1) {
    px += cx[1] * x, py += cy[1] * x, pz += cz[1] * x;
    if constexpr (kVelocity) vx = cx[1], vy = cy[1], vz = cz[1];
  }
  for (int k = 2; k < n; ++k) {
    const double tNext = twoX * tCur - tPrev;
    px += cx[k] * tNext, py += cy[k] * tNext, pz += cz[k] * tNext;
    if constexpr (kVelocity) {
      const double dNext = 2.0 * tCur + twoX * dCur - dPrev;
      vx += cx[k] * dNext, vy += cy[k] * dNext, vz += cz[k] * dNext;
      dPrev = dCur, dCur = dNext;
    }
    tPrev = tCur, tCur = tNext;
  }
  Sample out;
  out.p = {px, py, pz};
  if constexpr (kVelocity) out.v = Eigen::Vector3d(vx, vy, vz) * (2.0 * l.invSubLength);
  else out.v.setZero();
  return out;
}

template <bool kVelocity>
JplEphemeris::Sample JplEphemeris::geocentric(Body body, double jd1, double jd2) const {
  const Where w = locate(jd1, jd2);
  if (body == Body::Earth) return {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  const Sample moon = evaluate<kVelocity>(JplSeries::Moon, w);
  if (body == Body::Moon) return moon;
  // body - Earth = body - EMB + Moon / (1 + EMRAT)
  const Sample emb = evaluate<kVelocity>(JplSeries::EarthMoonBarycenter, w);
  const Sample b = evaluate<kVelocity>(seriesOf(body), w);
  return {(b.p - emb.p) + moon.p * moonToEarth_, (b.v - emb.v) + moon.v * moonToEarth_};
}

Eigen::Vector3d JplEphemeris::position(Body body, double jd1, double jd2) const {
  return geocentric<false>(body, jd1, jd2).p * 1000.0;
}

BodyState JplEphemeris::state(Body body, double jd1, double jd2) const {
  const Sample s = geocentric<true>(body, jd1, jd2);
  return {s.p * 1000.0, s.v * (1000.0 / kSecondsPerDay)};
}

JplEphemeris::ThirdBodies JplEphemeris::thirdBodies(double jd1, double jd2) const {
  const Where w = locate(jd1, jd2);
  // The position sums of evaluate<true> are those of evaluate<false>: one EMB and one Moon
  // evaluation serve the four bodies, with geocentric()'s arithmetic.
  const Sample moon = evaluate<true>(JplSeries::Moon, w);
  const Sample emb = evaluate<true>(JplSeries::EarthMoonBarycenter, w);
  const Sample sun = evaluate<true>(JplSeries::Sun, w);
  const Sample venus = evaluate<false>(JplSeries::Venus, w);
  const Sample jupiter = evaluate<false>(JplSeries::Jupiter, w);
  constexpr double kV = 1000.0 / kSecondsPerDay;
  ThirdBodies out;
  out.sun = {((sun.p - emb.p) + moon.p * moonToEarth_) * 1000.0,
             ((sun.v - emb.v) + moon.v * moonToEarth_) * kV};
  out.moon = {moon.p * 1000.0, moon.v * kV};
  out.venus = ((venus.p - emb.p) + moon.p * moonToEarth_) * 1000.0;
  out.jupiter = ((jupiter.p - emb.p) + moon.p * moonToEarth_) * 1000.0;
  return out;
}

SunMoon JplEphemeris::sunAndMoon(double jd1, double jd2) const {
  const Where w = locate(jd1, jd2);
  const Sample moon = evaluate<false>(JplSeries::Moon, w);
  const Sample emb = evaluate<false>(JplSeries::EarthMoonBarycenter, w);
  const Sample sun = evaluate<false>(JplSeries::Sun, w);
  return {((sun.p - emb.p) + moon.p * moonToEarth_) * 1000.0, moon.p * 1000.0};
}

Eigen::Vector3d JplEphemeris::position(Body body, const time::Epoch& e,
                                       const time::TimeScales& ts) const {
  const auto jd = ts.julianDate(e, time::TimeScale::TDB);
  return position(body, jd.jd1, jd.jd2);
}

BodyState JplEphemeris::state(Body body, const time::Epoch& e, const time::TimeScales& ts) const {
  const auto jd = ts.julianDate(e, time::TimeScale::TDB);
  return state(body, jd.jd1, jd.jd2);
}

BodyState JplEphemeris::barycentricState(Body body, double jd1, double jd2) const {
  const Where w = locate(jd1, jd2);
  Sample s;
  if (body == Body::Earth || body == Body::Moon) {
    const Sample emb = evaluate<true>(JplSeries::EarthMoonBarycenter, w);
    const Sample moon = evaluate<true>(JplSeries::Moon, w);
    s = {emb.p - moon.p * moonToEarth_, emb.v - moon.v * moonToEarth_};  // the Earth
    if (body == Body::Moon) s = {s.p + moon.p, s.v + moon.v};
  } else {
    s = evaluate<true>(seriesOf(body), w);
  }
  return {s.p * 1000.0, s.v * (1000.0 / kSecondsPerDay)};
}

std::optional<double> JplEphemeris::constant(std::string_view name) const {
  return data_.header.constant(name);
}

std::optional<double> JplEphemeris::gm(Body body) const {
  const auto v = constant(gmName(body));
  if (!v) return std::nullopt;
  const double au = auMeters();
  double gm = *v * au * au * au / (kSecondsPerDay * kSecondsPerDay);
  if (body == Body::Earth) gm *= emrat() * moonToEarth_;
  if (body == Body::Moon) gm *= moonToEarth_;
  return gm;
}

}  // namespace michi::ephem
