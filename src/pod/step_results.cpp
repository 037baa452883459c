#include "pod/step_results.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace michi::pod::detail {

namespace {

using nlohmann::json;

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
Eigen::Vector3d vec3(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }

// NaN (an unset sigma) is saved as null.
json number(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }
double number(const json& j) { return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>(); }

std::string bits(const std::vector<bool>& b) {
  std::string s(b.size(), '0');
  for (std::size_t i = 0; i < b.size(); ++i) s[i] = b[i] ? '1' : '0';
  return s;
}
std::vector<bool> bits(const std::string& s) {
  std::vector<bool> b(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) b[i] = s[i] == '1';
  return b;
}

}  // namespace

StepKey aprioriKey(const PodInputs& in, const PodOptions& opt) {
  StepKey k;
  k.binary().add("day", in.day).add("arc_h", opt.arc_h).add("interval_s", opt.station.interval_s);
  k.add("systems", opt.station.systems).add("srp", opt.srpGps + "/" + opt.srpQzss);
  for (const auto& s : opt.parameterSigmas) k.add("sigma", s);
  k.add("force_apriori", opt.forceApriori).add("long_arc_h", opt.longArc_h);
  for (const auto& s : in.satellites) k.add("sat", s);
  k.files(in.apriori).files(in.aprioriFallback).configSection("dynamics", in.configFile).configSection("fit", in.configFile);
  k.configSection("data", in.configFile);  // EOP, ephemerides, tables
  return k;
}

StepKey solutionKey(const StepKey& apriori, const std::vector<std::filesystem::path>& files, const PodInputs& in) {
  StepKey k = apriori;
  k.add("step", "solution").files(files).files(in.antennas).file(in.sinex).file(in.blq).files(in.navigation);
  k.configSection("pod", in.configFile).configSection("ppp", in.configFile).configSection("spp", in.configFile);
  if (in.previousEop)  // the continuity condition's values (used when pod.eop_continuity_sigma_mas > 0)
    k.add("previous_eop", fmt::format("{:.17g} {:.17g} {:.17g} {:.17g} {:.17g}", in.previousEop->reference.taiSeconds(),
                                      in.previousEop->xp_mas, in.previousEop->yp_mas,
                                      in.previousEop->xpRate_masPerDay, in.previousEop->ypRate_masPerDay));
  return k;
}

json saveAprioriOrbits(const NetworkOrbits& orbits, const std::vector<std::string>& warnings) {
  json sats = json::object();
  for (const auto& [prn, s] : orbits.satellites()) {
    json params = json::object();
    const auto& f = s.dynamics.forces;
    for (Eigen::Index i = 0; i < f.parameterCount(); ++i) params[f.parameter(i).name] = f.parameter(i).value;
    sats[prn] = {{"skip", s.skip}, {"position", vec(s.x0.position)}, {"velocity", vec(s.x0.velocity)},
                 {"mass_kg", s.x0.mass_kg}, {"parameters", params}, {"estimated", s.estimated},
                 {"force_apriori", s.forceApriori}, {"force_sigma", s.forceSigma}, {"clock_m", s.clock_m},
                 {"clock_rate", s.clockRate}, {"fit_rms_m", s.aprioriFit.rms3d_m}};
    json la = json::array();  // [seconds from the arc start, x, y, z]
    for (const OrbitSample& o : s.longArcSamples)
      la.push_back({o.epoch - orbits.arcStart(), o.position.x(), o.position.y(), o.position.z()});
    sats[prn]["long_arc_samples"] = la;
  }
  return {{"satellites", sats}, {"warnings", warnings}};
}

void restoreAprioriOrbits(const json& saved, const DynamicsFactory& factory, const PodOptions& opt,
                          NetworkOrbits& orbits, std::vector<std::string>& warnings) {
  const time::Epoch mid = orbits.grid().at(orbits.grid().count / 2);
  for (const auto& [prn, j] : saved.at("satellites").items()) {
    NetworkSatellite s;
    s.prn = prn;
    s.skip = j.at("skip").get<std::string>();
    // As aprioriOrbits makes the arc's model, with the fitted parameter values.
    s.dynamics = factory.make(prn, orbits.dynamicsStart(), orbits.arcEnd(), prn[0] == 'J' ? opt.srpQzss : opt.srpGps);
    auto& f = s.dynamics.forces;
    const json& params = j.at("parameters");
    for (Eigen::Index i = 0; i < f.parameterCount(); ++i)
      if (params.contains(f.parameter(i).name)) f.parameter(i).value = params.at(f.parameter(i).name).get<double>();
    s.x0 = orbit::InitialState{mid, vec3(j.at("position")), vec3(j.at("velocity")), j.at("mass_kg").get<double>(), prn};
    s.estimated = j.at("estimated").get<std::vector<std::size_t>>();
    s.forceApriori = j.at("force_apriori").get<std::vector<double>>();
    s.forceSigma = j.at("force_sigma").get<std::vector<double>>();
    s.clock_m = j.at("clock_m").get<std::vector<double>>();
    s.clockRate = j.at("clock_rate").get<double>();
    s.aprioriFit.rms3d_m = j.at("fit_rms_m").get<double>();
    s.aprioriFit.fitted = s.skip.empty();
    for (const auto& o : j.at("long_arc_samples"))
      s.longArcSamples.push_back({orbits.arcStart() + o.at(0).get<double>(),
                                  {o.at(1).get<double>(), o.at(2).get<double>(), o.at(3).get<double>()}});
    if (s.skip.empty()) s.clockEstimated.assign(orbits.grid().count, false);
    orbits.satellites()[prn] = std::move(s);
  }
  // The a priori trajectory (x0 corrections of the statistics are against it).
  orbits.propagate(opt.threads);
  for (auto& [prn, s] : orbits.satellites())
    if (s.skip.empty()) s.aprioriFit.trajectory = s.trajectory;
  for (const auto& w : saved.at("warnings")) warnings.push_back(w.get<std::string>());
}

json saveSolution(const NetworkOrbits& orbits, const std::vector<NetworkStation>& stations, const PodResult& res,
                  const Eigen::MatrixXd& stationCov) {
  json sats = json::object();
  for (const auto& [prn, s] : orbits.satellites()) {
    if (!s.skip.empty()) continue;
    json params = json::array();
    for (const std::size_t i : s.estimated) params.push_back(s.dynamics.forces.parameter(static_cast<Eigen::Index>(i)).value);
    json sigma = json::array();
    for (int i = 0; i < 6; ++i) sigma.push_back(number(s.x0Sigma(i)));
    sats[prn] = {{"position", vec(s.x0.position)}, {"velocity", vec(s.x0.velocity)}, {"parameters", params},
                 {"clock_m", s.clock_m}, {"clock_estimated", bits(s.clockEstimated)}, {"x0_sigma", sigma}};
  }
  json sta = json::object();
  for (const auto& ns : stations) {
    const PreparedStation& p = *ns.prepared;
    const State& st = p.state;
    json grad = json::array(), amb = json::array(), flags = json::array();
    for (const auto& g : st.gradient_m) grad.push_back({g.x(), g.y()});
    for (const auto& [a, v] : st.ambiguity_m) amb.push_back({a, v});
    for (std::size_t i = 0; i < p.cand.size(); ++i) {
      const Candidate& c = p.cand[i];
      if (!c.codeUsed || !c.phaseUsed) flags.push_back({i, c.codeUsed, c.phaseUsed, c.codeFlag, c.phaseFlag});
    }
    sta[ns.name()] = {{"candidates", p.cand.size()}, {"position", vec(st.position)}, {"clock_m", st.clock_m},
                      {"clock_set", bits(st.clockSet)}, {"zwd_m", st.zwd_m}, {"gradient_m", grad},
                      {"isb_m", st.isb_m}, {"ambiguity_m", amb}, {"flags", flags},
                      {"covariance_row", ns.covarianceRow}};
  }
  json its = json::array();
  for (const auto& i : res.iterations)
    its.push_back({i.number, i.sigma0, i.maxOrbitCorrection_m, i.maxStationCorrection_m, i.rejected, i.parameters,
                   i.observations, i.model_s, i.normals_s, i.solve_s});
  const std::vector<double> cov(stationCov.data(), stationCov.data() + stationCov.size());
  const EopCorrection& e = res.eop;
  const json eop = {e.estimated, e.xp_mas, e.yp_mas, e.xpRate_masPerDay, e.ypRate_masPerDay, e.lod_msPerDay,
                    e.xpSigma_mas, e.ypSigma_mas, e.xpRateSigma_masPerDay, e.ypRateSigma_masPerDay,
                    e.lodSigma_msPerDay};
  const PodAmbiguityReport& a = res.ambiguity;
  const json amb = {{"mode", a.mode}, {"arcs", a.arcs}, {"wide_lane_fixed", a.wideLaneFixed},
                    {"narrow_lane_fixed", a.narrowLaneFixed}, {"constraints", a.constraints},
                    {"stations_fixed", a.stationsFixed}, {"wrong", {a.wideLaneWrong, a.narrowLaneWrong, a.truthArcs}},
                    {"wide_lane_bias", a.wideLaneBias_cycles}, {"narrow_lane_bias", a.narrowLaneBias_cycles},
                    {"scatter", a.narrowLaneScatter_cycles}, {"core_scatter", a.narrowLaneCoreScatter_cycles}, {"seconds", a.seconds}, {"rounds", a.rounds}};
  return {{"satellites", sats}, {"stations", sta}, {"iterations", its}, {"sigma0", res.sigma0}, {"eop", eop},
          {"ambiguities", amb},
          {"observations", res.observations}, {"parameters", res.parameters},
          {"epoch_parameters", res.epochParameters}, {"covariance_size", stationCov.rows()}, {"covariance", cov}};
}

bool restoreSolution(const json& saved, NetworkOrbits& orbits, std::vector<NetworkStation>& stations,
                     PodResult& res, Eigen::MatrixXd& stationCov) {
  const json& sats = saved.at("satellites");
  const json& sta = saved.at("stations");
  // The same satellites and stations (with as many observations) as this run, or nothing.
  std::size_t used = 0;
  for (const auto& [prn, s] : orbits.satellites()) {
    if (!s.skip.empty()) continue;
    ++used;
    if (!sats.contains(prn) || sats.at(prn).at("parameters").size() != s.estimated.size() ||
        sats.at(prn).at("clock_m").size() != s.clock_m.size())
      return false;
  }
  if (used != sats.size() || stations.size() != sta.size()) return false;
  for (const auto& ns : stations)
    if (!sta.contains(ns.name()) || sta.at(ns.name()).at("candidates").get<std::size_t>() != ns.prepared->cand.size() ||
        sta.at(ns.name()).at("clock_m").size() != ns.prepared->state.clock_m.size())
      return false;
  for (auto& [prn, s] : orbits.satellites()) {
    if (!s.skip.empty()) continue;
    const json& j = sats.at(prn);
    s.x0.position = vec3(j.at("position"));
    s.x0.velocity = vec3(j.at("velocity"));
    for (std::size_t i = 0; i < s.estimated.size(); ++i)
      s.dynamics.forces.parameter(static_cast<Eigen::Index>(s.estimated[i])).value = j.at("parameters").at(i).get<double>();
    s.clock_m = j.at("clock_m").get<std::vector<double>>();
    s.clockEstimated = bits(j.at("clock_estimated").get<std::string>());
    for (int i = 0; i < 6; ++i) s.x0Sigma(i) = number(j.at("x0_sigma").at(static_cast<std::size_t>(i)));
  }
  for (auto& ns : stations) {
    const json& j = sta.at(ns.name());
    State& st = ns.prepared->state;
    st.position = vec3(j.at("position"));
    st.clock_m = j.at("clock_m").get<std::vector<double>>();
    st.clockSet = bits(j.at("clock_set").get<std::string>());
    st.zwd_m = j.at("zwd_m").get<std::vector<double>>();
    st.gradient_m.clear();
    for (const auto& g : j.at("gradient_m")) st.gradient_m.emplace_back(g.at(0).get<double>(), g.at(1).get<double>());
    st.isb_m = j.at("isb_m").get<double>();
    st.ambiguity_m.clear();
    for (const auto& a : j.at("ambiguity_m")) st.ambiguity_m[a.at(0).get<int>()] = a.at(1).get<double>();
    for (const auto& f : j.at("flags")) {
      Candidate& c = ns.prepared->cand.at(f.at(0).get<std::size_t>());
      c.codeUsed = f.at(1).get<bool>();
      c.phaseUsed = f.at(2).get<bool>();
      c.codeFlag = f.at(3).get<std::string>();
      c.phaseFlag = f.at(4).get<std::string>();
    }
    ns.covarianceRow = j.at("covariance_row").get<int>();
  }
  res.iterations.clear();
  for (const auto& i : saved.at("iterations")) {
    PodIteration it{i.at(0).get<int>(), i.at(1).get<double>(), i.at(2).get<double>(), i.at(3).get<double>(),
                    i.at(4).get<std::size_t>(), i.at(5).get<std::size_t>(), i.at(6).get<std::size_t>()};
    if (i.size() >= 10) {  // the timings of the run that saved it (absent in older saves)
      it.model_s = i.at(7).get<double>();
      it.normals_s = i.at(8).get<double>();
      it.solve_s = i.at(9).get<double>();
    }
    res.iterations.push_back(it);
  }
  res.sigma0 = saved.at("sigma0").get<double>();
  res.observations = saved.at("observations").get<std::size_t>();
  res.parameters = saved.at("parameters").get<std::size_t>();
  res.epochParameters = saved.at("epoch_parameters").get<std::size_t>();
  const auto n = saved.at("covariance_size").get<Eigen::Index>();
  const std::vector<double> cov = saved.at("covariance").get<std::vector<double>>();
  stationCov = Eigen::Map<const Eigen::MatrixXd>(cov.data(), n, n);
  // The EOP corrections, and their apparent displacement of every station (as the EOP family's
  // updates left it: pod/network_eop.hpp).
  const json& e = saved.at("eop");
  EopCorrection& c = res.eop;
  c.reference = orbits.grid().at(orbits.grid().count / 2);
  c.estimated = e.at(0).get<bool>();
  double* v[] = {&c.xp_mas, &c.yp_mas, &c.xpRate_masPerDay, &c.ypRate_masPerDay, &c.lod_msPerDay,
                 &c.xpSigma_mas, &c.ypSigma_mas, &c.xpRateSigma_masPerDay, &c.ypRateSigma_masPerDay,
                 &c.lodSigma_msPerDay};
  for (std::size_t i = 0; i < 10; ++i) *v[i] = e.at(i + 1).get<double>();
  if (c.estimated)
    for (auto& ns : stations)
      for (auto& g : ns.prepared->epochs) g.displacement += c.terrestrialShift(ns.prepared->apriori, g.t);
  // The ambiguity report (pod.json, and the biases of the OSB product).
  if (const auto it = saved.find("ambiguities"); it != saved.end()) {
    const json& j = *it;
    PodAmbiguityReport& r = res.ambiguity;
    r.mode = j.at("mode").get<std::string>();
    r.arcs = j.at("arcs").get<std::size_t>();
    r.wideLaneFixed = j.at("wide_lane_fixed").get<std::size_t>();
    r.narrowLaneFixed = j.at("narrow_lane_fixed").get<std::size_t>();
    r.constraints = j.at("constraints").get<std::size_t>();
    r.stationsFixed = j.at("stations_fixed").get<std::size_t>();
    r.wideLaneWrong = j.at("wrong").at(0).get<long>();
    r.narrowLaneWrong = j.at("wrong").at(1).get<long>();
    r.truthArcs = j.at("wrong").at(2).get<long>();
    r.wideLaneBias_cycles = j.at("wide_lane_bias").get<std::map<std::string, double>>();
    r.narrowLaneBias_cycles = j.at("narrow_lane_bias").get<std::map<std::string, double>>();
    r.narrowLaneScatter_cycles = j.at("scatter").get<double>();
    r.narrowLaneCoreScatter_cycles = j.value("core_scatter", r.narrowLaneScatter_cycles);
    r.seconds = j.at("seconds").get<double>();
    r.rounds = j.at("rounds").get<int>();
  }
  return true;
}

}  // namespace michi::pod::detail
