#pragma once
// A JSON file of a test's run (pod.json, a --json output), parsed. Header-only.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace michi::test {

inline nlohmann::json readJson(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

}  // namespace michi::test
