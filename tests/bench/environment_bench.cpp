// Cost of one force::Environment (Earth orientation + Sun, Moon, Venus, Jupiter) on the real
// EOP/DE405 of the tests: the fast path at() (tabulated TDB-TT and sub-daily EOP) against
// atExact() (every series evaluated), at epochs 71 ms apart as the light-time loop asks them.
// docs/performance.md quotes these.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "force/environment.hpp"
#include "support/real_environment.hpp"

namespace {

const michi::force::EnvironmentProvider& provider() {
  static const auto p = [] {
    const auto day = michi::test::realTimeScales()->fromCivil({2020, 6, 25, 0, 0, 0.0},
                                                             michi::time::TimeScale::GPST);
    return michi::test::realEnvironmentOver(day, day + 86400.0);
  }();
  return p;
}

template <bool kExact>
void BM_Environment(benchmark::State& state) {
  if (!std::filesystem::exists(michi::test::dataFile("jpl_ephem/de405_2014-12_2027-01/lnxp2015.405"))) {
    state.SkipWithError("data absent");
    return;
  }
  const auto day = michi::test::realTimeScales()->fromCivil({2020, 6, 25, 0, 0, 0.0},
                                                           michi::time::TimeScale::GPST);
  const auto& p = provider();
  double t = 0.0;
  for (auto _ : state) {
    const auto env = kExact ? p.atExact(day + t) : p.at(day + t);
    benchmark::DoNotOptimize(env);
    t = t >= 86000.0 ? 0.0 : t + 0.071;
  }
}
BENCHMARK(BM_Environment<false>)->Name("BM_EnvironmentAt");
BENCHMARK(BM_Environment<true>)->Name("BM_EnvironmentAtExact");

}  // namespace

BENCHMARK_MAIN();
