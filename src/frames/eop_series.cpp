#include "frames/eop_series.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/log.hpp"
#include "io/eop_file.hpp"
#include "time/calendar.hpp"

namespace michi::frames {

namespace {
constexpr std::int64_t kMjdUtcStart = 41317;  // 1972-01-01: UTC without rate offsets
constexpr double kMjdJ2000 = 51544.5;
constexpr double kTtMinusTai = 32.184;
constexpr double kDay = 86400.0;

std::string describe(const time::TimeScales& scales, const time::Epoch& e) {
  try {
    const auto c = scales.toCivil(e, time::TimeScale::UTC);
    return fmt::format("{}-{:02d}-{:02d}T{:02d}:{:02d}:{:06.3f} UTC", c.year, c.month, c.day, c.hour,
                       c.minute, c.second);
  } catch (const Error&) {
    const auto c = scales.toCivil(e, time::TimeScale::TAI);
    return fmt::format("{}-{:02d}-{:02d}T{:02d}:{:02d}:{:06.3f} TAI", c.year, c.month, c.day, c.hour,
                       c.minute, c.second);
  }
}

void checkOptions(const EopSeriesOptions& o) {
  const int n = o.interpolationPoints;
  if (n < 2 || n > 8 || n % 2 != 0)
    throw Error(fmt::format("earth_orientation.interpolation_points must be even and in 2..8, "
                            "got {}",
                            n));
}

double mjdOf(const time::Epoch& e, double offset) {
  return kMjdJ2000 + (static_cast<double>(e.taiWhole()) + (e.taiFrac() + offset)) / kDay;
}
}  // namespace

EopSeriesOptions EopSeriesOptions::fromConfig(const Config& root,
                                              const std::filesystem::path& dataDir) {
  const Config eo = root.section("earth_orientation");
  EopSeriesOptions o;
  o.interpolationPoints = static_cast<int>(eo.getInt("interpolation_points"));
  o.subdaily.oceanTides = eo.getBool("subdaily_ocean_tides");
  o.subdaily.libration = eo.getBool("subdaily_libration");
  const std::filesystem::path tables = root.section("data").getString("iers2010_tables");
  o.iersTablesDir = tables.is_absolute() ? tables : dataDir / tables;
  try {
    checkOptions(o);
  } catch (const Error& e) {
    throw Error(fmt::format("{}: {}", eo.origin("interpolation_points"), e.what()));
  }
  return o;
}

EopSeries::EopSeries(io::EopData data, std::shared_ptr<const time::LeapSeconds> leapSeconds,
                     EopSeriesOptions options)
    : source_(data.source), scales_(std::move(leapSeconds)), options_(std::move(options)) {
  checkOptions(options_);
  const auto& leap = scales_.leapSeconds();
  for (const auto& row : data.rows) {
    if (row.mjdUtc < static_cast<double>(kMjdUtcStart)) continue;  // C04 starts in 1962
    const auto day = static_cast<std::int64_t>(std::floor(row.mjdUtc));
    // Rows past the leap-second table's expiry are predictions: converted without a warning
    // (the warning comes when an epoch there is used).
    const int dat = leap.taiMinusUtc(day, false);
    const double t =
        (scales_.fromMjd(day, (row.mjdUtc - static_cast<double>(day)) * kDay, time::TimeScale::TAI) +
         static_cast<double>(dat))
            .taiSeconds();
    // The leap-second step removed: UT1-TAI = (UT1-UTC) - (TAI-UTC).
    const double ut1MinusTai =
        row.ut1Reference == io::Ut1Reference::TAI ? row.ut1MinusUtc_s : row.ut1MinusUtc_s - dat;
    main_.t.push_back(t);
    main_.v.push_back({row.xp_rad, row.yp_rad, ut1MinusTai});
    if (row.hasLod) lod_.t.push_back(t), lod_.v.push_back({row.lod_s, 0.0, 0.0});
    if (row.hasDxDy) nutation_.t.push_back(t), nutation_.v.push_back({row.dX_rad, row.dY_rad, 0.0});
  }
  if (main_.t.size() < static_cast<std::size_t>(options_.interpolationPoints))
    throw Error(fmt::format("{}: {} EOP rows from 1972 on, fewer than the {} interpolation points",
                            source_, main_.t.size(), options_.interpolationPoints));
  if (options_.subdaily.oceanTides || options_.subdaily.libration)
    subdaily_ = std::make_shared<const SubdailyEopModel>(options_.iersTablesDir, options_.subdaily);
}

std::optional<std::array<double, 3>> EopSeries::interpolate(const Track& track, double t) const {
  const auto n = static_cast<std::ptrdiff_t>(track.t.size());
  const std::ptrdiff_t half = options_.interpolationPoints / 2;
  // The last node <= t. Rows are (nearly always) daily: try the index that a uniform spacing
  // gives and its neighbours first (the binary search over ~19000 rows was a visible part of
  // every Environment); the answer is that of upper_bound either way.
  std::ptrdiff_t i = -1;
  if (n >= 2 && t >= track.t.front() && t < track.t.back()) {
    const double spacing = (track.t.back() - track.t.front()) / static_cast<double>(n - 1);
    const auto g = std::clamp<std::ptrdiff_t>(
        static_cast<std::ptrdiff_t>((t - track.t.front()) / spacing), 0, n - 2);
    for (std::ptrdiff_t c = std::max<std::ptrdiff_t>(0, g - 1); c <= std::min(n - 2, g + 1); ++c)
      if (track.t[c] <= t && t < track.t[c + 1]) {
        i = c;
        break;
      }
  }
  if (i < 0) i = std::upper_bound(track.t.begin(), track.t.end(), t) - track.t.begin() - 1;
  // At a node near the end, bracket it from the left: [t(i-1), t(i)] has one more node after it.
  if (i >= 1 && i + half >= n && t == track.t[i]) --i;
  if (i < 0 || i - half + 1 < 0 || i + half >= n) return std::nullopt;
  // Lagrange polynomial through nodes lo..hi, abscissae in days from t (x = 0 at t).
  const std::ptrdiff_t lo = i - half + 1, hi = i + half;
  std::array<double, 3> out{0.0, 0.0, 0.0};
  // w_k = prod_{j != k} (0 - x_j) / prod_{j != k} (x_k - x_j): one division per node.
  std::array<double, 8> x{};
  for (std::ptrdiff_t k = lo; k <= hi; ++k) x[k - lo] = (track.t[k] - t) / kDay;
  const std::ptrdiff_t m = hi - lo + 1;
  for (std::ptrdiff_t k = 0; k < m; ++k) {
    double num = 1.0, den = 1.0;
    for (std::ptrdiff_t j = 0; j < m; ++j)
      if (j != k) num *= -x[j], den *= x[k] - x[j];
    const double w = num / den;
    for (std::size_t c = 0; c < 3; ++c) out[c] += w * track.v[lo + k][c];
  }
  return out;
}

void EopSeries::outOfSpan(const time::Epoch& e) const {
  throw OutOfSpanError(fmt::format(
      "EOP: {} is outside the span of {} ({} .. {} for {}-point interpolation)", describe(scales_, e),
      source_, describe(scales_, firstEpoch()), describe(scales_, lastEpoch()),
      options_.interpolationPoints));
}

EopValues EopSeries::interpolated(const time::Epoch& e) const {
  const double t = e.taiSeconds();
  const auto main = interpolate(main_, t);
  if (!main) outOfSpan(e);
  EopValues v;
  v.xp_rad = (*main)[0];
  v.yp_rad = (*main)[1];
  v.ut1MinusTai_s = (*main)[2];
  v.ut1MinusUtc_s = v.ut1MinusTai_s - scales_.offsetFromTai(e, time::TimeScale::UTC);
  if (const auto lod = interpolate(lod_, t)) {
    v.lod_s = (*lod)[0];
  } else {
    log::warnOnce("eop-no-lod:" + source_,
                  fmt::format("{} has no LOD around {}: LOD taken as zero", source_, describe(scales_, e)));
  }
  if (const auto nut = interpolate(nutation_, t)) {
    v.dX_rad = (*nut)[0];
    v.dY_rad = (*nut)[1];
  } else {
    log::warnOnce("eop-no-dxdy:" + source_,
                  fmt::format("{} has no dX, dY around {}: celestial pole offsets taken as zero",
                              source_, describe(scales_, e)));
  }
  return v;
}

SubdailyEopCorrection EopSeries::subdaily(const time::Epoch& e, double ut1MinusTai_s) const {
  if (!subdaily_) return {};
  return subdaily_->at(tidalArguments(mjdOf(e, kTtMinusTai), mjdOf(e, ut1MinusTai_s)));
}

EopValues EopSeries::at(const time::Epoch& e) const {
  EopValues v = interpolated(e);
  if (!subdaily_) return v;
  const SubdailyEopCorrection c = subdaily(e, v.ut1MinusTai_s);
  v.xp_rad += c.xp_rad;
  v.yp_rad += c.yp_rad;
  v.ut1MinusTai_s += c.ut1_s;
  v.ut1MinusUtc_s += c.ut1_s;
  v.lod_s += c.lod_s;
  return v;
}

time::Epoch EopSeries::firstEpoch() const {
  return time::Epoch::fromTaiSeconds(main_.t[options_.interpolationPoints / 2 - 1]);
}

time::Epoch EopSeries::lastEpoch() const {
  return time::Epoch::fromTaiSeconds(main_.t[main_.t.size() - options_.interpolationPoints / 2]);
}

EopSeries loadEopSeries(const Config& root, const std::filesystem::path& dataDir,
                        std::shared_ptr<const time::LeapSeconds> leapSeconds) {
  const std::filesystem::path file = root.section("data").getString("eop");
  return EopSeries(io::readEop(file.is_absolute() ? file : dataDir / file), std::move(leapSeconds),
                   EopSeriesOptions::fromConfig(root, dataDir));
}

}  // namespace michi::frames
