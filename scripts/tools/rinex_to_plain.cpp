// rinex_to_plain: reads a RINEX observation file with michi's reader (RINEX 2/3/4, Hatanaka CRX,
// .gz) and writes it as plain RINEX 3.04 with michi's writer, keeping only the given systems.
// For clients that cannot read Hatanaka files (Debian rtklib without crx2rnx), used by
// scripts/acceptance-pod-products.sh, which compiles it against the build's static libraries.
//   rinex_to_plain LEAP_SECONDS_LIST IN OUT [SYSTEMS, default G]
#include <cstdio>
#include <exception>
#include <memory>
#include <set>
#include <string>

#include "io/leap_seconds_list.hpp"
#include "io/rinex_obs.hpp"
#include "io/rinex_obs_writer.hpp"
#include "time/time_scales.hpp"

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: rinex_to_plain LEAP_SECONDS_LIST IN OUT [SYSTEMS]\n");
    return 2;
  }
  try {
    using namespace michi;
    const time::TimeScales scales(std::make_shared<time::LeapSeconds>(io::readLeapSecondsList(argv[1])));
    io::RinexObsOptions opt;
    const std::string systems = argc > 4 ? argv[4] : "G";
    opt.systems = std::set<char>(systems.begin(), systems.end());
    io::RinexObsData data = io::readRinexObs(argv[2], scales, opt);
    for (auto it = data.header.obsTypes.begin(); it != data.header.obsTypes.end();)
      it = opt.systems.count(it->first) ? std::next(it) : data.header.obsTypes.erase(it);
    if (systems.size() == 1) data.header.system = systems[0];
    io::RinexObsWriteOptions w;
    w.date = "20201220 000000 UTC";
    io::writeRinexObs(argv[3], data, scales, w);
    std::printf("%s: %zu epochs written to %s\n", argv[2], data.epochs.size(), argv[3]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rinex_to_plain: %s\n", e.what());
    return 1;
  }
  return 0;
}
