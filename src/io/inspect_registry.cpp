// The one place where readers register with `michi inspect` (GROOPS pattern: adding a format is
// one reader file plus one line here). Order matters: more specific detectors first.
#include "io/inspect.hpp"
#include "io/jpl_de.hpp"
#include "io/leap_seconds_list.hpp"
#include "io/iers_finals.hpp"
#include "io/eop_c04_14.hpp"
#include "io/eop_c04_20_csv.hpp"
#include "io/igs_erp.hpp"
#include "io/sp3.hpp"
#include "io/icgem.hpp"
#include "io/orbex.hpp"
#include "io/fes_ocean_tide.hpp"
#include "io/rinex_nav.hpp"
#include "io/rinex_obs.hpp"
#include "io/rinex_clock.hpp"
#include "io/antex.hpp"
#include "io/ngs_antenna.hpp"
#include "io/blq.hpp"
#include "io/sinex.hpp"
#include "io/crd.hpp"
#include "io/cpf.hpp"
#include "io/bias_sinex.hpp"

namespace michi::io {

const std::vector<FormatInspector>& formatInspectors() {
  static const std::vector<FormatInspector> all = [] {
    std::vector<FormatInspector> v;
    v.push_back(leapSecondsListInspector());
    v.push_back(igsErpInspector());
    v.push_back(eopC04_20CsvInspector());
    v.push_back(eopC04_14Inspector());
    v.push_back(iersFinalsInspector());
    v.push_back(jplDeInspector());
    v.push_back(sp3Inspector());
    v.push_back(icgemInspector());
    v.push_back(orbexInspector());
    v.push_back(fesOceanTideInspector());
    v.push_back(rinexObsInspector());
    v.push_back(rinexNavInspector());
    v.push_back(rinexClockInspector());
    v.push_back(antexInspector());
    v.push_back(ngsAntennaInspector());
    v.push_back(blqInspector());
    v.push_back(sinexInspector());
    v.push_back(crdInspector());
    v.push_back(cpfInspector());
    v.push_back(biasSinexInspector());
    return v;
  }();
  return all;
}

}  // namespace michi::io
