#include "force/environment.hpp"

#include <algorithm>

namespace michi::force {

namespace {
constexpr double kMargin_s = 6.0 * 3600.0;  // backward integration, light time, turn look-ahead
// Table steps (error budget in environment.hpp and docs/performance.md).
constexpr double kTdbStep_s = 3600.0;
constexpr double kSubdailyStep_s = 900.0;
}  // namespace

EnvironmentProvider::EnvironmentProvider(std::shared_ptr<const time::TimeScales> scales,
                                         std::shared_ptr<const frames::EopSeries> eop,
                                         std::shared_ptr<const ephem::JplEphemeris> ephemeris,
                                         const time::Epoch& start, const time::Epoch& end,
                                         frames::CipSeries cip, double cipStep_s)
    : scales_(std::move(scales)),
      eop_(std::move(eop)),
      ephemeris_(std::move(ephemeris)),
      pole_(start - kMargin_s, end + kMargin_s, cipStep_s, cip) {
  const time::Epoch a = start - kMargin_s, b = end + kMargin_s;
  const time::TimeScales* scales_p = scales_.get();
  tdbMinusTai_ = std::make_shared<const time::TabulatedSeries<1>>(
      a, b, kTdbStep_s, [scales_p](const time::Epoch& t) {
        return std::array<double, 1>{scales_p->offsetFromTai(t, time::TimeScale::TDB)};
      });
  if (eop_->hasSubdaily()) {
    const frames::EopSeries* eop_p = eop_.get();
    subdaily_ = std::make_shared<const time::TabulatedSeries<4>>(
        a, b, kSubdailyStep_s, [eop_p](const time::Epoch& t) {
          // The tidal arguments take UT1 from the daily series at t; a node within 3.5 h
          // outside the EOP span takes the UT1 of the span's edge instead (a UT1 error of 1 s
          // changes the terms by < 2e-13 rad; at() throws there anyway).
          const time::Epoch c = std::clamp(t, eop_p->firstEpoch(), eop_p->lastEpoch());
          const frames::SubdailyEopCorrection s =
              eop_p->subdaily(t, eop_p->interpolated(c).ut1MinusTai_s);
          return std::array<double, 4>{s.xp_rad, s.yp_rad, s.ut1_s, s.lod_s};
        });
  }
}

Environment EnvironmentProvider::finish(const time::Epoch& e, Environment env) const {
  const frames::EarthRotation rot(e, env.eop, pole_);
  env.gcrsToItrs = rot.gcrsToItrs();
  env.itrsToGcrs = rot.itrsToGcrs();
  const auto b = ephemeris_->thirdBodies(env.tdb.jd1, env.tdb.jd2);  // = state()/position()
  env.sun = b.sun.position;
  env.sunVelocity = b.sun.velocity;
  env.moon = b.moon.position;
  env.moonVelocity = b.moon.velocity;
  env.venus = b.venus;
  env.jupiter = b.jupiter;
  return env;
}

Environment EnvironmentProvider::at(const time::Epoch& e) const {
  Environment env;
  env.epoch = e;
  env.tt = frames::julianDateTt(e);
  // The TDB Julian date split at its midnight, as TimeScales::julianDate gives it (to 1 ulp):
  // julianDateUt1 splits e + offset for any offset from TAI.
  env.tdb = frames::julianDateUt1(e, tdbMinusTai_->at(e)[0]);
  env.eop = eop_->interpolated(e);
  if (subdaily_) {
    const auto c = subdaily_->at(e);
    env.eop.xp_rad += c[0];
    env.eop.yp_rad += c[1];
    env.eop.ut1MinusTai_s += c[2];
    env.eop.ut1MinusUtc_s += c[2];
    env.eop.lod_s += c[3];
  }
  return finish(e, std::move(env));
}

Eigen::Matrix3d EnvironmentProvider::itrsToGcrs(const time::Epoch& e) const {
  frames::EopValues eop = eop_->interpolated(e);
  if (subdaily_) {
    const auto c = subdaily_->at(e);
    eop.xp_rad += c[0];
    eop.yp_rad += c[1];
    eop.ut1MinusTai_s += c[2];
  }
  return frames::EarthRotation(e, eop, pole_).itrsToGcrs();
}

Environment EnvironmentProvider::atExact(const time::Epoch& e) const {
  Environment env;
  env.epoch = e;
  env.tt = frames::julianDateTt(e);
  env.tdb = scales_->julianDate(e, time::TimeScale::TDB);
  env.eop = eop_->at(e);
  return finish(e, std::move(env));
}

}  // namespace michi::force
