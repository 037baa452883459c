#include "pod/network_eop.hpp"

#include <fmt/format.h>

#include <cmath>

#include "pod/network_normals.hpp"

namespace michi::pod {

namespace {
constexpr double kMasToRad = M_PI / (180.0 * 3600.0 * 1000.0);
constexpr double kDay_s = 86400.0;
// dERA/dUT1 (rad/s), IERS 2010 eq. 5.15.
constexpr double kEraRate = 2.0 * M_PI * 1.00273781191135448 / kDay_s;
}  // namespace

double EopCorrection::dut1_s(const time::Epoch& t) const {
  return -lod_msPerDay * 1e-3 * ((t - reference) / kDay_s);
}

void EopCorrection::anglesAt(const time::Epoch& t, double& dxp, double& dyp, double& dera) const {
  const double days = (t - reference) / kDay_s;
  dxp = (xp_mas + xpRate_masPerDay * days) * kMasToRad;
  dyp = (yp_mas + ypRate_masPerDay * days) * kMasToRad;
  dera = kEraRate * dut1_s(t);
}

Eigen::Matrix<double, 3, 5> EopCorrection::shiftPartials(const Eigen::Vector3d& r,
                                                         const time::Epoch& t) const {
  const double days = (t - reference) / kDay_s;
  const Eigen::Vector3d px = Eigen::Vector3d(-r.z(), 0.0, r.x()) * kMasToRad;
  const Eigen::Vector3d py = Eigen::Vector3d(0.0, r.z(), -r.y()) * kMasToRad;
  // dUT1 = -LOD * days (ms) -> dERA = kEraRate * dUT1 (s).
  const Eigen::Vector3d pu = Eigen::Vector3d(-r.y(), r.x(), 0.0) * (kEraRate * -1e-3 * days);
  Eigen::Matrix<double, 3, 5> m;
  m << px, py, px * days, py * days, pu;
  return m;
}

Eigen::Vector3d EopCorrection::terrestrialShift(const Eigen::Vector3d& r, const time::Epoch& t) const {
  Eigen::Matrix<double, 5, 1> p;
  p << xp_mas, yp_mas, xpRate_masPerDay, ypRate_masPerDay, lod_msPerDay;
  return shiftPartials(r, t) * p;
}

io::IgsErpFile erpProduct(const EopCorrection& eop, const force::EnvironmentProvider& env,
                          int stations, int satellites, const std::string& centre) {
  const time::Epoch t = eop.reference;
  const frames::EopValues a = env.at(t).eop;
  const frames::EopValues before = env.at(t - kDay_s / 2).eop, after = env.at(t + kDay_s / 2).eop;
  io::IgsErpFile f;
  f.text = {fmt::format("{} michi pod: pole, pole rates and LOD estimated{}; UT1-UTC a priori",
                        centre, eop.estimated ? "" : " (not: a priori values)")};
  io::IgsErpRecord r;
  r.mjd = env.timeScales().julianDate(t, time::TimeScale::UTC).mjd();
  r.xp_rad = a.xp_rad + eop.xp_mas * kMasToRad;
  r.yp_rad = a.yp_rad + eop.yp_mas * kMasToRad;
  r.ut1MinusUtc_s = a.ut1MinusUtc_s;
  r.lod_s = a.lod_s + eop.lod_msPerDay * 1e-3;
  r.xpSigma_rad = eop.xpSigma_mas * kMasToRad;
  r.ypSigma_rad = eop.ypSigma_mas * kMasToRad;
  r.lodSigma_s = eop.lodSigma_msPerDay * 1e-3;
  r.xpRate_radPerDay = after.xp_rad - before.xp_rad + eop.xpRate_masPerDay * kMasToRad;
  r.ypRate_radPerDay = after.yp_rad - before.yp_rad + eop.ypRate_masPerDay * kMasToRad;
  r.xpRateSigma_radPerDay = eop.xpRateSigma_masPerDay * kMasToRad;
  r.ypRateSigma_radPerDay = eop.ypRateSigma_masPerDay * kMasToRad;
  r.nr = stations;
  r.nf = satellites;
  f.records.push_back(r);
  return f;
}

EopJoin EopJoin::of(const EopCorrection& previous, const time::Epoch& at, double sigma_mas) {
  EopJoin j;
  j.at = at;
  j.xp_mas = previous.xpAt_mas(at);
  j.yp_mas = previous.ypAt_mas(at);
  j.sigma_mas = sigma_mas;
  return j;
}

namespace detail {

namespace {

// The EOP family: five global parameters; the update moves every station's epoch
// displacements by the equivalent terrestrial shift of the correction, so that the next
// linearisation sees the corrected EOP.
class EarthOrientation final : public Parametrization {
 public:
  EarthOrientation(std::vector<NetworkStation>& s, EopCorrection& eop, std::optional<EopJoin> join)
      : st_(s), eop_(eop), join_(std::move(join)) {
    eop_.estimated = true;
  }
  const char* name() const override { return "earth orientation"; }
  void registerParameters(estim::ParameterSet& ps) override {
    i0_ = static_cast<int>(ps.size());
    for (const char* c : {"xp", "yp", "xp_rate", "yp_rate", "lod"})
      ps.add({estim::ParameterType::Other, "EOP", c});
  }
  void design(const ObservationRef& o, std::vector<int>& gi, std::vector<double>& gv) const override {
    const PreparedStation& p = *o.station.prepared;
    const Eigen::Matrix<double, 1, 5> row =
        -o.c.e.transpose() * eop_.shiftPartials(p.apriori, p.epochs[o.c.epoch].t);
    for (int j = 0; j < 5; ++j) {
      gi.push_back(i0_ + j);
      gv.push_back(row(j));
    }
  }
  // The join with the previous day: x(at) = x_prev(at) for x_p and y_p, one row each on the
  // offset and the rate (the correction at `at` is offset + rate (at - reference)).
  void constrain(estim::SparseNormalEquations& ne) const override {
    if (!join_ || !(join_->sigma_mas > 0)) return;
    const double dt_day = (join_->at - eop_.reference) / 86400.0;
    const double p = 1.0 / (join_->sigma_mas * join_->sigma_mas);
    const double values[] = {1.0, dt_day};
    const int xp[] = {i0_, i0_ + 2}, yp[] = {i0_ + 1, i0_ + 3};
    ne.add(xp, values, join_->xp_mas - eop_.xpAt_mas(join_->at), p);
    ne.add(yp, values, join_->yp_mas - eop_.ypAt_mas(join_->at), p);
  }
  double update(const Eigen::VectorXd& dx) override {
    EopCorrection step;
    step.reference = eop_.reference;
    step.xp_mas = dx(i0_);
    step.yp_mas = dx(i0_ + 1);
    step.xpRate_masPerDay = dx(i0_ + 2);
    step.ypRate_masPerDay = dx(i0_ + 3);
    step.lod_msPerDay = dx(i0_ + 4);
    eop_.xp_mas += step.xp_mas;
    eop_.yp_mas += step.yp_mas;
    eop_.xpRate_masPerDay += step.xpRate_masPerDay;
    eop_.ypRate_masPerDay += step.ypRate_masPerDay;
    eop_.lod_msPerDay += step.lod_msPerDay;
    for (auto& s : st_)
      for (auto& g : s.prepared->epochs) g.displacement += step.terrestrialShift(s.prepared->apriori, g.t);
    return 0.0;
  }
  std::vector<std::size_t> sigmaIndices() const override {
    std::vector<std::size_t> v;
    for (int j = 0; j < 5; ++j) v.push_back(static_cast<std::size_t>(i0_ + j));
    return v;
  }
  void storeCovariance(const Eigen::MatrixXd& cov, std::size_t offset) override {
    auto sd = [&](int j) {
      const auto k = static_cast<Eigen::Index>(offset) + j;
      return std::sqrt(std::max(0.0, cov(k, k)));
    };
    eop_.xpSigma_mas = sd(0);
    eop_.ypSigma_mas = sd(1);
    eop_.xpRateSigma_masPerDay = sd(2);
    eop_.ypRateSigma_masPerDay = sd(3);
    eop_.lodSigma_msPerDay = sd(4);
  }

 private:
  std::vector<NetworkStation>& st_;
  EopCorrection& eop_;
  std::optional<EopJoin> join_;
  int i0_ = 0;
};

}  // namespace

std::unique_ptr<Parametrization> makeEarthOrientation(std::vector<NetworkStation>& stations,
                                                      EopCorrection& eop, std::optional<EopJoin> join) {
  return std::make_unique<EarthOrientation>(stations, eop, std::move(join));
}

}  // namespace detail

}  // namespace michi::pod
