#include "time/time_scales.hpp"

#include <erfa.h>
#include <erfam.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "time/epoch_text.hpp"

#include "core/error.hpp"

namespace michi::time {

namespace {

constexpr std::int64_t kMjdJ2000Day = 51544;   // 2000-01-01 0h; J2000.0 is 12h of it
constexpr std::int64_t kSecondsPerDay = 86400;
constexpr std::int64_t kMjdGpsEpoch = 44244;   // 1980-01-06
constexpr double kGpstMinusTai = -19.0;

std::int64_t floorDiv(std::int64_t a, std::int64_t b) {
  return a / b - ((a % b != 0) && ((a < 0) != (b < 0)));
}

// Seconds since J2000.0 in some uniform scale, split: whole (int64) + fraction.
struct Split {
  std::int64_t whole;
  double frac;
};

Split shift(const Epoch& e, double offset) {
  const Epoch s = e + offset;
  return {s.taiWhole(), s.taiFrac()};
}

// Day number (MJD) and seconds of day of a split value.
void dayAndSeconds(const Split& s, std::int64_t& mjd, std::int64_t& sodWhole) {
  const std::int64_t w = s.whole + kSecondsPerDay / 2;  // seconds since 2000-01-01 0h
  const std::int64_t day = floorDiv(w, kSecondsPerDay);
  mjd = kMjdJ2000Day + day;
  sodWhole = w - day * kSecondsPerDay;
}

CivilTime civilOf(std::int64_t mjd, std::int64_t sodWhole, double frac) {
  CivilTime t;
  dateOfMjd(mjd, t.year, t.month, t.day);
  if (sodWhole >= kSecondsPerDay) {  // inside a UTC leap second
    t.hour = 23;
    t.minute = 59;
    t.second = static_cast<double>(60 + (sodWhole - kSecondsPerDay)) + frac;
    return t;
  }
  t.hour = static_cast<int>(sodWhole / 3600);
  t.minute = static_cast<int>((sodWhole % 3600) / 60);
  t.second = static_cast<double>(sodWhole % 60) + frac;
  return t;
}

// Seconds since J2000.0 (in the scale of t) of 0h of MJD day plus sod.
Epoch uniform(std::int64_t mjd, double sod) {
  const double w = std::floor(sod);
  return Epoch::fromTaiSeconds((mjd - kMjdJ2000Day) * kSecondsPerDay - kSecondsPerDay / 2 +
                                   static_cast<std::int64_t>(w),
                               sod - w);
}

// TDB - TT at the geocentre (ERFA eraDtdb, Fairhead & Bretagnon 1990), argument TT as JD.
double tdbMinusTt(const Epoch& tt) {
  const double days = (static_cast<double>(tt.taiWhole()) + tt.taiFrac()) / 86400.0;
  return eraDtdb(ERFA_DJ00, days, 0.0, 0.0, 0.0, 0.0);
}

}  // namespace

TimeScales::TimeScales(std::shared_ptr<const LeapSeconds> leapSeconds)
    : leap_(std::move(leapSeconds)) {}

const LeapSeconds& TimeScales::leapSeconds() const {
  if (!leap_) throw Error("UTC needs the leap-second table (data.leap_seconds), none was loaded");
  return *leap_;
}

double TimeScales::offsetFromTai(const Epoch& e, TimeScale scale) const {
  if (auto c = constantOffsetFromTai(scale)) return *c;
  if (scale == TimeScale::TDB) return ERFA_TTMTAI + tdbMinusTt(e + ERFA_TTMTAI);
  // UTC: the entry in force at e, comparing in TAI (see toCivil for the leap second itself).
  const LeapSeconds& leap = leapSeconds();
  const std::int64_t taiDay = kMjdJ2000Day + floorDiv(e.taiWhole() + kSecondsPerDay / 2, kSecondsPerDay);
  const auto& first = leap.entries().front();
  if (e < uniform(first.mjd, 0.0) + static_cast<double>(first.taiMinusUtc))
    leap.taiMinusUtc(first.mjd - 1);  // throws OutOfSpanError: UTC before 1972
  leap.taiMinusUtc(taiDay);           // warns once past the table's expiry
  // The last entry in force at e, searched from the newest: epochs of the POD are after the
  // last leap second, so this is one comparison instead of ~28 (this function is called for
  // every Environment through EopSeries::interpolated). Entries are sorted by MJD with
  // increasing start epochs, so the result is that of a forward search.
  const auto& entries = leap.entries();
  for (auto it = entries.rbegin(); it != entries.rend(); ++it)
    if (!(uniform(it->mjd, 0.0) + static_cast<double>(it->taiMinusUtc) > e))
      return -static_cast<double>(it->taiMinusUtc);
  return -static_cast<double>(first.taiMinusUtc);
}

Epoch TimeScales::fromCivil(const CivilTime& t, TimeScale scale) const {
  if (auto err = checkCivil(t)) throw Error(*err);
  const std::int64_t mjd = mjdOfDate(t.year, t.month, t.day);
  if (t.second >= 60.0) {
    const bool leapDay = scale == TimeScale::UTC && leapSeconds().dayLength(mjd) == 86401;
    if (!leapDay || t.hour != 23 || t.minute != 59)
      throw Error(fmt::format("{}-{:02d}-{:02d}T{:02d}:{:02d}:{} does not exist in {}: second 60 "
                              "only at the end of a UTC day with a leap second",
                              t.year, t.month, t.day, t.hour, t.minute, t.second,
                              rinexName(scale)));
  }
  // Whole seconds kept apart from the fraction: 86399.9999999996 as one double loses ~1e-11 s.
  const double wholeSecond = std::floor(t.second);
  const Epoch u = uniform(mjd, t.hour * 3600.0 + t.minute * 60.0 + wholeSecond) +
                  (t.second - wholeSecond);
  return fromUniform(u, mjd, scale);
}

Epoch TimeScales::fromMjd(std::int64_t mjd, double sod, TimeScale scale) const {
  return fromUniform(uniform(mjd, sod), mjd, scale);
}

Epoch TimeScales::fromUniform(const Epoch& u, std::int64_t mjd, TimeScale scale) const {
  if (auto c = constantOffsetFromTai(scale)) return u - *c;
  if (scale == TimeScale::UTC)
    return u + static_cast<double>(leapSeconds().taiMinusUtc(mjd));
  // TDB: TT = TDB - (TDB - TT)(TT); one fixed-point step is exact to 1e-11 s.
  Epoch tt = u - tdbMinusTt(u);
  tt = u - tdbMinusTt(tt);
  return tt - ERFA_TTMTAI;
}

CivilTime TimeScales::toCivil(const Epoch& e, TimeScale scale) const {
  std::int64_t mjd, sodWhole;
  if (scale != TimeScale::UTC) {
    const Split s = shift(e, offsetFromTai(e, scale));
    dayAndSeconds(s, mjd, sodWhole);
    return civilOf(mjd, sodWhole, s.frac);
  }
  // UTC: the leap second inserted before entry i+1 is the TAI second in which UTC with the old
  // offset has already reached 0h of the new day while the new offset is not yet in force.
  const auto& entries = leapSeconds().entries();
  const double dat = -offsetFromTai(e, TimeScale::UTC);
  const Split s = shift(e, -dat);
  dayAndSeconds(s, mjd, sodWhole);
  for (const auto& entry : entries) {
    if (entry.mjd == mjd && entry.taiMinusUtc > dat) {
      // UTC with the old offset says 0h of the new day: it is 23:59:60 of the previous one.
      return civilOf(mjd - 1, sodWhole + kSecondsPerDay, s.frac);
    }
  }
  return civilOf(mjd, sodWhole, s.frac);
}

std::string TimeScales::iso(const Epoch& e, TimeScale scale, int decimals) const {
  decimals = std::clamp(decimals, 0, 12);
  CivilTime c = toCivil(e, scale);
  const double unit = std::pow(10.0, -decimals);
  const double rounded = std::round(c.second / unit) * unit;
  const double limit = c.second >= 60.0 ? 61.0 : 60.0;
  if (rounded >= limit) c = toCivil(e + (rounded - c.second), scale);  // carry on the epoch
  c.second = std::max(0.0, std::round(c.second / unit) * unit);
  return formatIso(c, decimals);
}

JulianDate TimeScales::julianDate(const Epoch& e, TimeScale scale) const {
  const CivilTime c = toCivil(e, scale);
  const std::int64_t mjd = mjdOfDate(c.year, c.month, c.day);
  const double sod = c.hour * 3600.0 + c.minute * 60.0 + c.second;
  // ERFA's quasi-JD for UTC: on a day with a leap second the fraction is sod / 86401.
  const double dayLength = scale == TimeScale::UTC ? leapSeconds().dayLength(mjd) : 86400.0;
  return {static_cast<double>(mjd) + 2400000.5, sod / dayLength};
}

GpsWeekTime TimeScales::gpsWeek(const Epoch& e) {
  const Split s = shift(e, kGpstMinusTai);
  const std::int64_t sinceGps =
      s.whole - ((kMjdGpsEpoch - kMjdJ2000Day) * kSecondsPerDay - kSecondsPerDay / 2);
  const std::int64_t week = floorDiv(sinceGps, 7 * kSecondsPerDay);
  return {static_cast<int>(week),
          static_cast<double>(sinceGps - week * 7 * kSecondsPerDay) + s.frac};
}

Epoch TimeScales::fromGpsWeek(int week, double sow) {
  return uniform(kMjdGpsEpoch + 7 * static_cast<std::int64_t>(week), sow) - kGpstMinusTai;
}

YearDoy TimeScales::yearDoy(const Epoch& e, TimeScale scale) const {
  const CivilTime c = toCivil(e, scale);
  return {c.year, dayOfYear(c.year, c.month, c.day),
          c.hour * 3600.0 + c.minute * 60.0 + c.second};
}

Epoch TimeScales::fromYearDoy(int year, int doy, double sod, TimeScale scale) const {
  const int days = isLeapYear(year) ? 366 : 365;
  if (doy < 1 || doy > days)
    throw Error(fmt::format("day of year {} out of range 1..{} for {}", doy, days, year));
  if (!(sod >= 0.0 && sod < 86401.0)) throw Error(fmt::format("seconds of day {} out of range", sod));
  return fromMjd(mjdOfDate(year, 1, 1) + doy - 1, sod, scale);
}

}  // namespace michi::time
