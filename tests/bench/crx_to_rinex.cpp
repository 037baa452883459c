// crx_to_rinex IN OUT: writes the RINEX text of a Hatanaka (CRX 1/3, plain/.gz/.Z) observation
// file with michi's decoder (io/hatanaka), so that scripts/bench-ppp.sh can give RTKLIB's
// rnx2rtkp (which reads no CRX) the same observations as michi. Not a benchmark: a tool.
#include <cstdio>
#include <exception>
#include <fstream>
#include <stdexcept>
#include <string>

#include "io/hatanaka.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: crx_to_rinex IN.crx[.gz] OUT.rnx\n");
    return 2;
  }
  try {
    const std::string text = michi::io::readHatanakaFile(argv[1]);
    std::ofstream out(argv[2], std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error(std::string("cannot write ") + argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "crx_to_rinex: %s\n", e.what());
    return 1;
  }
  return 0;
}
