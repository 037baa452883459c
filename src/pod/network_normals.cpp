#include "pod/network_normals.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include "core/error.hpp"
#include "core/parallel.hpp"

namespace michi::pod::detail {

namespace {

using estim::Parameter;
using estim::ParameterType;

bool used(const Candidate& c) { return c.modelled && (c.codeUsed || c.phaseUsed); }

// --- station coordinates, with the datum --------------------------------------------------
// Datum (pod.datum): "nnt+nnr": no-net-translation and no-net-rotation of the fiducial
// stations' corrections from their a priori (SINEX) positions, sum(d_i) = 0 and
// sum(u_i x d_i) = 0 with u_i the unit position vector (so both conditions are in metres),
// each with sigma datumSigma_m; "nnr": the rotation only, the origin then comes from the
// orbits' dynamics (the centre of mass), which is right when the a priori coordinates are of
// another epoch: an NNT to them forces their mean plate motion (2016-044 against IGS20 at
// 2020.9: 7 cm in Z) between the stations and the dynamical origin, and the orbits absorb it
// (measured: 22 cm against 2x cm with NNR only). Every coordinate loosely constrained
// (looseSigma_m) to keep the system regular. "fiducial": each fiducial coordinate constrained
// to its a priori value with sigma datumSigma_m, the others loose.
class StationCoordinates final : public Parametrization {
 public:
  StationCoordinates(const PodOptions& o, std::vector<NetworkStation>& s) : opt_(o), st_(s) {}
  const char* name() const override { return "station coordinates"; }
  void registerParameters(estim::ParameterSet& ps) override {
    idx_.assign(st_.size(), -1);
    for (std::size_t s = 0; s < st_.size(); ++s) {
      const auto& cand = st_[s].prepared->cand;
      if (std::none_of(cand.begin(), cand.end(), used)) continue;
      idx_[s] = static_cast<int>(ps.add({ParameterType::StationPosition, st_[s].name(), "x"}));
      ps.add({ParameterType::StationPosition, st_[s].name(), "y"});
      ps.add({ParameterType::StationPosition, st_[s].name(), "z"});
    }
  }
  void design(const ObservationRef& o, std::vector<int>& gi, std::vector<double>& gv) const override {
    const int i0 = idx_[index(o.station)];
    for (int a = 0; a < 3; ++a) {
      gi.push_back(i0 + a);
      gv.push_back(-o.c.e(a));  // d rho / d r_station
    }
  }
  void constrain(estim::SparseNormalEquations& ne) const override {
    std::vector<std::size_t> fid;
    for (std::size_t s = 0; s < st_.size(); ++s)
      if (idx_[s] >= 0 && st_[s].fiducial) fid.push_back(s);
    const bool nnr = opt_.datum == "nnr" || opt_.datum == "nnt+nnr";
    const bool minimum = nnr && fid.size() >= 3;
    for (std::size_t s = 0; s < st_.size(); ++s) {
      if (idx_[s] < 0) continue;
      const Eigen::Vector3d off = st_[s].prepared->state.position - st_[s].prepared->apriori;
      const double sigma = (!minimum && st_[s].fiducial) ? opt_.datumSigma_m : opt_.looseSigma_m;
      for (int a = 0; a < 3; ++a) ne.constrain(static_cast<std::size_t>(idx_[s] + a), -off(a), 1.0 / (sigma * sigma));
    }
    if (!minimum) return;
    const double p = 1.0 / (opt_.datumSigma_m * opt_.datumSigma_m);
    // NNT: sum over fiducials of (offset + d) = 0, per axis.
    for (int a = 0; a < 3 && opt_.datum == "nnt+nnr"; ++a) {
      std::vector<int> gi;
      std::vector<double> gv;
      double l = 0.0;
      for (std::size_t s : fid) {
        gi.push_back(idx_[s] + a);
        gv.push_back(1.0);
        l -= (st_[s].prepared->state.position - st_[s].prepared->apriori)(a);
      }
      ne.add(gi, gv, l, p);
    }
    // NNR: sum of u x (offset + d) = 0; (u x d)_a = sum_b M_ab d_b with M = [u]x.
    for (int a = 0; a < 3; ++a) {
      std::vector<int> gi;
      std::vector<double> gv;
      double l = 0.0;
      for (std::size_t s : fid) {
        const Eigen::Vector3d u = st_[s].prepared->apriori.normalized();
        Eigen::Matrix3d m;
        m << 0, -u.z(), u.y(), u.z(), 0, -u.x(), -u.y(), u.x(), 0;
        for (int b = 0; b < 3; ++b) {
          gi.push_back(idx_[s] + b);
          gv.push_back(m(a, b));
        }
        l -= (m * (st_[s].prepared->state.position - st_[s].prepared->apriori))(a);
      }
      ne.add(gi, gv, l, p);
    }
  }
  std::vector<std::size_t> sigmaIndices() const override {
    std::vector<std::size_t> v;
    for (std::size_t s = 0; s < st_.size(); ++s)
      if (idx_[s] >= 0)
        for (int a = 0; a < 3; ++a) v.push_back(static_cast<std::size_t>(idx_[s] + a));
    return v;
  }
  void storeCovariance(const Eigen::MatrixXd& cov, std::size_t offset) override {
    int row = 0;
    for (std::size_t s = 0; s < st_.size(); ++s) {
      st_[s].covarianceRow = idx_[s] >= 0 ? row : -1;
      if (idx_[s] < 0) continue;
      st_[s].report.covariance = cov.block<3, 3>(static_cast<Eigen::Index>(offset) + row, static_cast<Eigen::Index>(offset) + row);
      row += 3;
    }
    joint_ = cov.block(static_cast<Eigen::Index>(offset), static_cast<Eigen::Index>(offset), row, row);
  }
  const Eigen::MatrixXd& joint() const { return joint_; }
  double update(const Eigen::VectorXd& dx) override {
    double worst = 0.0;
    for (std::size_t s = 0; s < st_.size(); ++s) {
      if (idx_[s] < 0) continue;
      const Eigen::Vector3d d = dx.segment<3>(idx_[s]);
      st_[s].prepared->state.position += d;
      worst = std::max(worst, d.norm());
    }
    return worst;
  }

 private:
  std::size_t index(const NetworkStation& s) const { return static_cast<std::size_t>(&s - st_.data()); }
  const PodOptions& opt_;
  std::vector<NetworkStation>& st_;
  std::vector<int> idx_;
  Eigen::MatrixXd joint_;
};

// --- troposphere: ZWD nodes (piecewise linear) and N/E gradients per station ---------------
class Troposphere final : public Parametrization {
 public:
  Troposphere(const PodOptions& o, std::vector<NetworkStation>& s) : opt_(o), st_(s) {}
  const char* name() const override { return "troposphere"; }
  void registerParameters(estim::ParameterSet& ps) override {
    ztd_.assign(st_.size(), {});
    grad_.assign(st_.size(), {});
    for (std::size_t s = 0; s < st_.size(); ++s) {
      const PreparedStation& p = *st_[s].prepared;
      const ParameterBins& bins = *p.bins;
      std::vector<bool> uz(bins.ztdCount(), false), ug(bins.gradientCount(), false);
      for (const auto& c : p.cand) {
        if (!used(c)) continue;
        const ZtdWeights zw = bins.ztdWeights(c.epoch);
        if (zw.w0 > 0.0) uz[zw.k0] = true;
        if (zw.w1 > 0.0) uz[zw.k1] = true;
        ug[bins.gradBin(c.epoch)] = true;
      }
      ztd_[s].assign(uz.size(), -1);
      grad_[s].assign(ug.size(), -1);
      for (std::size_t b = 0; b < uz.size(); ++b)
        if (uz[b]) ztd_[s][b] = static_cast<int>(ps.add({ParameterType::ZenithDelay, st_[s].name(), std::to_string(b)}));
      for (std::size_t b = 0; b < ug.size(); ++b)
        if (ug[b]) {
          Parameter n{ParameterType::TroposphereGradient, st_[s].name(), fmt::format("N{}", b)};
          n.constraintSigma = opt_.station.gradientSigma_m;
          grad_[s][b] = static_cast<int>(ps.add(n));
          Parameter e{ParameterType::TroposphereGradient, st_[s].name(), fmt::format("E{}", b)};
          e.constraintSigma = opt_.station.gradientSigma_m;
          ps.add(e);
        }
    }
  }
  void design(const ObservationRef& o, std::vector<int>& gi, std::vector<double>& gv) const override {
    const std::size_t s = index(o.station);
    const ParameterBins& bins = *o.station.prepared->bins;
    const ZtdWeights zw = bins.ztdWeights(o.c.epoch);
    if (zw.w0 > 0.0) { gi.push_back(ztd_[s][zw.k0]); gv.push_back(o.c.mw * zw.w0); }
    if (zw.w1 > 0.0) { gi.push_back(ztd_[s][zw.k1]); gv.push_back(o.c.mw * zw.w1); }
    const int g = grad_[s][bins.gradBin(o.c.epoch)];
    gi.push_back(g);
    gv.push_back(o.c.mgN);
    gi.push_back(g + 1);
    gv.push_back(o.c.mgE);
  }
  void constrain(estim::SparseNormalEquations& ne) const override {
    // Gradients: the correction towards zero total gradient (the a priori is 0).
    for (std::size_t s = 0; s < st_.size(); ++s)
      for (std::size_t b = 0; b < grad_[s].size(); ++b) {
        if (grad_[s][b] < 0) continue;
        const double p = 1.0 / (opt_.station.gradientSigma_m * opt_.station.gradientSigma_m);
        const Eigen::Vector2d& g = st_[s].prepared->state.gradient_m[b];
        ne.constrain(static_cast<std::size_t>(grad_[s][b]), -g(0), p);
        ne.constrain(static_cast<std::size_t>(grad_[s][b] + 1), -g(1), p);
      }
  }
  double update(const Eigen::VectorXd& dx) override {
    for (std::size_t s = 0; s < st_.size(); ++s) {
      State& st = st_[s].prepared->state;
      for (std::size_t b = 0; b < ztd_[s].size(); ++b)
        if (ztd_[s][b] >= 0) st.zwd_m[b] += dx(ztd_[s][b]);
      for (std::size_t b = 0; b < grad_[s].size(); ++b)
        if (grad_[s][b] >= 0) st.gradient_m[b] += dx.segment<2>(grad_[s][b]);
    }
    return 0.0;
  }

 private:
  std::size_t index(const NetworkStation& s) const { return static_cast<std::size_t>(&s - st_.data()); }
  const PodOptions& opt_;
  std::vector<NetworkStation>& st_;
  std::vector<std::vector<int>> ztd_, grad_;
};

// --- receiver GPS-QZSS code bias and float IF ambiguities per station ----------------------
class StationBiases final : public Parametrization {
 public:
  explicit StationBiases(std::vector<NetworkStation>& s) : st_(s) {}
  const char* name() const override { return "ambiguities and ISB"; }
  void registerParameters(estim::ParameterSet& ps) override {
    isb_.assign(st_.size(), -1);
    amb_.assign(st_.size(), {});
    for (std::size_t s = 0; s < st_.size(); ++s) {
      const PreparedStation& p = *st_[s].prepared;
      bool g = false, j = false;
      std::set<int> arcs;
      for (const auto& c : p.cand) {
        if (!c.modelled) continue;
        if (c.codeUsed) (p.sats[c.sat].system == 'J' ? j : g) = true;
        if (c.phaseUsed) arcs.insert(c.arc);
      }
      if (g && j) isb_[s] = static_cast<int>(ps.add({ParameterType::InterSystemBias, st_[s].name(), "J"}));
      for (int a : arcs)
        amb_[s][a] = static_cast<int>(ps.add({ParameterType::Ambiguity, st_[s].name(), std::to_string(a)}));
    }
  }
  void design(const ObservationRef& o, std::vector<int>& gi, std::vector<double>& gv) const override {
    const std::size_t s = index(o.station);
    if (o.phase) {
      gi.push_back(amb_[s].at(o.c.arc));
      gv.push_back(1.0);
    } else if (isb_[s] >= 0 && o.sat.system == 'J') {
      gi.push_back(isb_[s]);
      gv.push_back(1.0);
    }
  }
  // Datum of the ISBs: shifting every QZSS satellite clock against every station's ISB (code)
  // and QZSS ambiguities (phase) leaves the observations unchanged, so the ISBs sum to zero
  // (the QZSS clocks are then in the network's mean GPS-QZSS offset).
  void constrain(estim::SparseNormalEquations& ne) const override {
    std::vector<int> gi;
    std::vector<double> gv;
    double l = 0.0;
    for (std::size_t s = 0; s < st_.size(); ++s)
      if (isb_[s] >= 0) {
        gi.push_back(isb_[s]);
        gv.push_back(1.0);
        l -= st_[s].prepared->state.isb_m;
      }
    if (!gi.empty()) ne.add(gi, gv, l, 1.0e6);
    // Fixed integers (ambiguity resolution): sum c_k (B_k + dB_k) = value, at the current B.
    for (const auto& c : fixed_) {
      std::vector<int> ci;
      std::vector<double> cv;
      double lc = c.value_m;
      for (const auto& [s, arc, coef] : c.terms) {
        const auto it = amb_[s].find(arc);
        if (it == amb_[s].end()) break;  // the arc lost its phase to screening: condition dropped
        ci.push_back(it->second);
        cv.push_back(coef);
        lc -= coef * st_[s].prepared->state.ambiguity_m.at(arc);
      }
      if (ci.size() == c.terms.size()) ne.add(ci, cv, lc, 1.0 / (fixedSigma_m_ * fixedSigma_m_));
    }
  }
  void setFixed(std::vector<AmbiguityConstraint> c, double sigma_m) {
    fixed_ = std::move(c);
    fixedSigma_m_ = sigma_m;
  }
  double update(const Eigen::VectorXd& dx) override {
    for (std::size_t s = 0; s < st_.size(); ++s) {
      State& st = st_[s].prepared->state;
      if (isb_[s] >= 0) st.isb_m += dx(isb_[s]);
      for (const auto& [a, i] : amb_[s]) st.ambiguity_m[a] += dx(i);
    }
    return 0.0;
  }

 private:
  std::size_t index(const NetworkStation& s) const { return static_cast<std::size_t>(&s - st_.data()); }
  std::vector<NetworkStation>& st_;
  std::vector<int> isb_;
  std::vector<std::map<int, int>> amb_;
  std::vector<AmbiguityConstraint> fixed_;
  double fixedSigma_m_ = 1.0e-4;
};

// --- satellite orbits: initial state and force-model parameters ---------------------------
// d rho / d p = e^T d r_sat(t_emission) / d p, e the GCRS unit vector receiver -> satellite,
// the partials from the variational equations (Phi, S of orbit/trajectory).
class Orbits final : public Parametrization {
 public:
  Orbits(const PodOptions& opt, std::vector<NetworkStation>& s, NetworkOrbits& o) : opt_(opt), st_(s), orbits_(o) {}
  const char* name() const override { return "orbits"; }
  void registerParameters(estim::ParameterSet& ps) override {
    std::set<std::string> seen;
    for (const auto& s : st_)
      for (const auto& c : s.prepared->cand)
        if (used(c)) seen.insert(s.prepared->sats[c.sat].prn);
    idx_.clear();
    for (const std::string& prn : seen) {
      const NetworkSatellite& sat = orbits_.satellites().at(prn);
      idx_[prn] = static_cast<int>(ps.size());
      for (const std::string& n : sat.parameterNames()) ps.add({ParameterType::OrbitElement, prn, n});
    }
  }
  void design(const ObservationRef& o, std::vector<int>& gi, std::vector<double>& gv) const override {
    if (&o.c != o.cache.orbitRowOf) {
      o.cache.orbitRowOf = &o.c;
      o.cache.orbitRow = o.c.eGcrs.transpose() * orbits_.positionPartials(o.sat.prn, o.c.emission);
    }
    const Eigen::RowVectorXd& row = o.cache.orbitRow;
    const int i0 = idx_.at(o.sat.prn);
    for (Eigen::Index j = 0; j < row.size(); ++j) {
      gi.push_back(i0 + static_cast<int>(j));
      gv.push_back(row(j));
    }
  }
  void constrain(estim::SparseNormalEquations& ne) const override {
    for (const auto& [prn, i0] : idx_) {
      const NetworkSatellite& s = orbits_.satellites().at(prn);
      for (std::size_t j = 0; j < s.estimated.size(); ++j) {
        if (s.forceSigma[j] <= 0.0) continue;
        const double now = s.dynamics.forces.parameter(static_cast<Eigen::Index>(s.estimated[j])).value;
        ne.constrain(static_cast<std::size_t>(i0 + 6 + static_cast<int>(j)), s.forceApriori[j] - now,
                     1.0 / (s.forceSigma[j] * s.forceSigma[j]));
      }
      addLongArcSamples(ne, s, i0);
    }
  }
  double update(const Eigen::VectorXd& dx) override {
    double worst = 0.0;
    for (const auto& [prn, i0] : idx_) {
      const std::size_t n = 6 + orbits_.satellites().at(prn).estimated.size();
      worst = std::max(worst, orbits_.correct(prn, dx.segment(i0, static_cast<Eigen::Index>(n))));
    }
    return worst;
  }
  std::vector<std::size_t> sigmaIndices() const override {
    std::vector<std::size_t> v;
    for (const auto& [prn, i0] : idx_)
      for (int a = 0; a < 6; ++a) v.push_back(static_cast<std::size_t>(i0 + a));
    return v;
  }
  void storeCovariance(const Eigen::MatrixXd& cov, std::size_t offset) override {
    for (const auto& [prn, i0] : idx_) {
      NetworkSatellite& s = orbits_.satellites().at(prn);
      for (int a = 0; a < 6; ++a, ++offset)
        s.x0Sigma(a) = std::sqrt(std::max(0.0, cov(static_cast<Eigen::Index>(offset), static_cast<Eigen::Index>(offset))));
    }
  }

 private:
  // A long arc: the a priori positions before the day as observations of the orbit, x(t) =
  // sample, through the variational partials (sigma pod.long_arc_sigma_m per coordinate).
  void addLongArcSamples(estim::SparseNormalEquations& ne, const NetworkSatellite& s, int i0) const {
    const double p = 1.0 / (opt_.longArcSigma_m * opt_.longArcSigma_m);
    std::vector<int> gi;
    std::vector<double> gv;
    for (const OrbitSample& o : s.longArcSamples) {
      const Eigen::MatrixXd P = orbits_.positionPartials(s.prn, o.epoch);
      const Eigen::Vector3d d = o.position - s.trajectory.at(o.epoch, false).position;
      for (int a = 0; a < 3; ++a) {
        gi.clear();
        gv.clear();
        for (Eigen::Index j = 0; j < P.cols(); ++j) {
          gi.push_back(i0 + static_cast<int>(j));
          gv.push_back(P(a, j));
        }
        ne.add(gi, gv, d(a), p);
      }
    }
  }

  const PodOptions& opt_;
  std::vector<NetworkStation>& st_;
  NetworkOrbits& orbits_;
  std::map<std::string, int> idx_;
};

// Union-find over the clocks of one epoch (stations and satellites joined by observations).
struct Components {
  std::vector<int> parent;
  explicit Components(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) { return parent[i] == i ? i : parent[i] = find(parent[i]); }
  void join(int a, int b) { parent[find(a)] = find(b); }
};


EpochRanges epochRanges(const std::vector<NetworkStation>& stations, std::size_t nGrid) {
  EpochRanges r(nGrid);
  for (std::size_t s = 0; s < stations.size(); ++s) {
    const auto& cand = stations[s].prepared->cand;
    forEachEpoch(cand, [&](std::size_t i, std::size_t j) {
      r[stations[s].grid[cand[i].epoch]].emplace_back(s, i, j);
    });
  }
  return r;
}

}  // namespace

NetworkNormals::NetworkNormals(const PodOptions& options, std::vector<NetworkStation>& stations,
                               NetworkOrbits& orbits)
    : options_(options), stations_(stations), orbits_(orbits) {
  families_.push_back(std::make_unique<StationCoordinates>(options_, stations_));
  families_.push_back(std::make_unique<Troposphere>(options_, stations_));
  families_.push_back(std::make_unique<StationBiases>(stations_));
  families_.push_back(std::make_unique<Orbits>(options_, stations_, orbits_));
  eop_.reference = orbits_.grid().at(orbits_.grid().count / 2);
  if (options_.estimateEop) families_.push_back(makeEarthOrientation(stations_, eop_, options_.eopJoin));
}

NetworkNormals::~NetworkNormals() = default;

void NetworkNormals::setAmbiguityConstraints(std::vector<AmbiguityConstraint> c, double sigma_m) {
  static_cast<StationBiases&>(*families_[2]).setFixed(std::move(c), sigma_m);
}

// The epochs in two parts of about equal observation counts, formed on two threads (pod.threads
// >= 2) and merged in order: the same normal equations on one thread or two.
void NetworkNormals::addEpochs(const estim::ParameterSet& ps, estim::SparseNormalEquations& ne,
                               std::vector<std::vector<int>>& blockOf) {
  const EpochRanges ranges = epochRanges(stations_, orbits_.grid().count);
  std::vector<std::size_t> rows(ranges.size(), 0);
  std::size_t total = 0;
  for (std::size_t k = 0; k < ranges.size(); ++k) {
    for (const auto& [s, i, j] : ranges[k]) rows[k] += j - i;
    total += rows[k];
  }
  std::size_t mid = 0;
  for (std::size_t sum = 0; mid < ranges.size() && 2 * sum < total; ++mid) sum += rows[mid];
  // The first part goes straight into ne (after the constraints), the second into its own
  // system, merged after it: memory about 1.5 x that of one system, not 2 x.
  estim::SparseNormalEquations second(ps);
  parallelFor(2, options_.threads, [&](std::size_t p) {
    if (p == 0) addEpochRange(ranges, 0, mid, ne, blockOf);
    else addEpochRange(ranges, mid, ranges.size(), second, blockOf);
  });
  const int offset = static_cast<int>(ne.epochs());
  for (std::size_t k = mid; k < ranges.size(); ++k)
    for (int& b : blockOf[k]) b += offset;
  ne.merge(std::move(second));
}

// Per network epoch: the receiver clocks of the stations and the satellite clocks observed,
// the rows of every used code and phase observation, a zero-mean condition on the satellite
// clock corrections of each connected part, then the pre-elimination.
void NetworkNormals::addEpochRange(const EpochRanges& ranges, std::size_t begin, std::size_t end,
                                   estim::SparseNormalEquations& ne,
                                   std::vector<std::vector<int>>& blockOf) const {
  std::vector<int> gi, ei;
  std::vector<double> gv, ev;
  DesignCache cache;
  for (std::size_t k = begin; k < end; ++k) {
    std::vector<std::string> names;
    std::map<std::size_t, int> rcv;
    std::map<std::string, int> sat;
    for (const auto& [s, i, j] : ranges[k])
      for (std::size_t c = i; c < j; ++c) {
        const Candidate& cd = stations_[s].prepared->cand[c];
        if (!used(cd)) continue;
        if (!rcv.count(s)) {
          rcv[s] = static_cast<int>(names.size());
          names.push_back("rclk:" + stations_[s].name());
        }
        const std::string& prn = stations_[s].prepared->sats[cd.sat].prn;
        if (!sat.count(prn)) {
          sat[prn] = static_cast<int>(names.size());
          names.push_back("sclk:" + prn);
        }
      }
    if (names.empty()) continue;
    blockOf[k].assign(1, static_cast<int>(ne.epochs()));
    ne.beginEpoch(names);
    Components comp(names.size());
    for (const auto& [s, i, j] : ranges[k])
      for (std::size_t c = i; c < j; ++c) {
        const NetworkStation& st = stations_[s];
        const Candidate& cd = st.prepared->cand[c];
        if (!used(cd)) continue;
        const Satellite& sv = st.prepared->sats[cd.sat];
        const int ir = rcv.at(s), is = sat.at(sv.prn);
        comp.join(ir, is);
        for (int type = 0; type < 2; ++type) {
          const bool phase = type == 1;
          if (phase ? !cd.phaseUsed : !cd.codeUsed) continue;
          gi.clear();
          gv.clear();
          const ObservationRef o{st, sv, cd, phase, cache};
          for (const auto& f : families_) f->design(o, gi, gv);
          ei.assign({ir, is});
          ev.assign({1.0, -1.0});
          ne.addEpochRow(gi, gv, ei, ev, phase ? cd.lPhase : cd.lCode, phase ? cd.pPhase : cd.pCode);
        }
      }
    // Clock datum: per connected part, the satellite clock corrections sum to zero.
    std::map<int, std::vector<int>> parts;
    for (const auto& [prn, i] : sat) parts[comp.find(i)].push_back(i);
    for (const auto& [root, idx] : parts)
      ne.constrainEpoch(idx, std::vector<double>(idx.size(), 1.0), 0.0, 1.0e6);
    ne.endEpoch();
  }
}

NetworkSolveStats NetworkNormals::solveOnce(bool withSigmas) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  estim::ParameterSet ps;
  for (const auto& f : families_) f->registerParameters(ps);
  estim::SparseNormalEquations ne(ps);
  for (const auto& f : families_) f->constrain(ne);
  std::vector<std::vector<int>> blockOf(orbits_.grid().count);
  addEpochs(ps, ne, blockOf);
  estim::SparseSolveOptions so;
  if (withSigmas)
    for (const auto& f : families_)
      for (std::size_t i : f->sigmaIndices()) so.covarianceOf.push_back(i);
  const auto t1 = Clock::now();
  const estim::SparseSolution sol = ne.solve(so);
  const auto t2 = Clock::now();
  if (withSigmas) {
    std::size_t offset = 0;
    for (const auto& f : families_) {
      f->storeCovariance(sol.covariance, offset);
      offset += f->sigmaIndices().size();
    }
    stationCovariance_ = static_cast<const StationCoordinates&>(*families_[0]).joint();
  }
  NetworkSolveStats stats;
  stats.normals_s = std::chrono::duration<double>(t1 - t0).count();
  stats.solve_s = std::chrono::duration<double>(t2 - t1).count();
  stats.sigma0 = sol.sigma0;
  stats.observations = sol.observations;
  stats.parameters = ps.size();  // global; the epoch parameters are counted apart
  stats.epochParameters = sol.parameters - ps.size();
  stats.maxStation_m = families_[0]->update(sol.dx);
  for (std::size_t f = 1; f < families_.size(); ++f) {
    const double d = families_[f]->update(sol.dx);
    if (std::string(families_[f]->name()) == "orbits") stats.maxOrbit_m = d;
  }
  // Epoch parameters: receiver clocks into the stations, satellite clocks into the orbits.
  std::map<std::string, std::size_t> stationOf;
  // Per station: network epoch -> its local epoch.
  std::vector<std::map<std::size_t, std::size_t>> localOf(stations_.size());
  for (std::size_t s = 0; s < stations_.size(); ++s) {
    stationOf["rclk:" + stations_[s].name()] = s;
    for (std::size_t e = 0; e < stations_[s].grid.size(); ++e) localOf[s][stations_[s].grid[e]] = e;
  }
  for (std::size_t k = 0; k < blockOf.size(); ++k) {
    if (blockOf[k].empty()) continue;
    const std::size_t b = static_cast<std::size_t>(blockOf[k][0]);
    const auto& names = ne.epochNames(b);
    const auto& est = ne.epochEstimated(b);
    const Eigen::VectorXd& x2 = sol.epochDx[b];
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (!est[i]) continue;
      if (names[i].rfind("rclk:", 0) == 0) {
        const std::size_t s = stationOf.at(names[i]);
        stations_[s].prepared->state.clock_m[localOf[s].at(k)] += x2(static_cast<Eigen::Index>(i));
      } else {
        NetworkSatellite& sv = orbits_.satellites().at(names[i].substr(5));
        sv.clock_m[k] += x2(static_cast<Eigen::Index>(i));
        sv.clockEstimated[k] = true;
      }
    }
  }
  return stats;
}

}  // namespace michi::pod::detail
