#include "support/test_data.hpp"

#include <unistd.h>

#include <cstdlib>

#include "core/paths.hpp"

namespace michi::test {

std::filesystem::path dataDir() {
  if (const char* env = std::getenv("MICHI_DATA"); env && *env) return env;
  return michi::sourceDir().parent_path() / "shared" / "data";
}

std::filesystem::path dataFile(const std::string& relative) { return dataDir() / relative; }

std::filesystem::path testFile(const std::string& relative) {
  return std::filesystem::path(MICHI_TEST_DIR) / "data" / relative;
}

std::filesystem::path tempDir(const std::string& name) {
  // One folder per process: CTest runs the tests of one suite as separate processes in
  // parallel, and a suite's shared set-up (e.g. SimulatedDay) must not delete another's files.
  auto dir = std::filesystem::temp_directory_path() /
             ("michi-test-" + name + "-" + std::to_string(static_cast<long>(getpid())));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace michi::test
