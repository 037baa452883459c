#include "pod/step_cache.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <fstream>
#include <unistd.h>

#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/paths.hpp"

namespace michi::pod {

namespace fs = std::filesystem;

StepKey& StepKey::add(const std::string& name, const std::string& value) {
  // FNV-1a 64 (Fowler, Noll, Vo) over "name=value\n".
  for (const char c : name + "=" + value + "\n") {
    h_ ^= static_cast<unsigned char>(c);
    h_ *= 1099511628211ull;
  }
  return *this;
}

StepKey& StepKey::add(const std::string& name, double value) { return add(name, fmt::format("{:.17g}", value)); }

StepKey& StepKey::file(const fs::path& p) {
  std::error_code ec;
  const auto size = fs::file_size(p, ec);
  if (ec) return add("file " + p.string(), "absent");
  const auto t = fs::last_write_time(p, ec).time_since_epoch();
  return add("file " + p.string(),
             fmt::format("{} bytes, {} ns", size, std::chrono::duration_cast<std::chrono::nanoseconds>(t).count()));
}

StepKey& StepKey::files(const std::vector<fs::path>& ps) {
  for (const auto& p : ps) file(p);
  return *this;
}

StepKey& StepKey::configSection(const std::string& name, const fs::path& userFile) {
  add("default " + name, YAML::Dump(YAML::Load(Config::defaultText())[name]));
  // A user file without the section leaves the key as without a user file.
  if (!userFile.empty())
    if (const YAML::Node user = YAML::LoadFile(userFile.string())[name]; user.IsDefined() && !user.IsNull())
      add("user " + name, YAML::Dump(user));
  return *this;
}

StepKey& StepKey::binary() {
  std::error_code ec;
  add("version", version());
  return file(fs::read_symlink("/proc/self/exe", ec));
}

std::string StepKey::hex() const { return fmt::format("{:016x}", h_); }

StepCache::StepCache(fs::path dir, bool enabled) : dir_(std::move(dir)), enabled_(enabled) {
  if (enabled_) removeStaleTemporaries(dir_);
}

std::optional<nlohmann::json> StepCache::load(const std::string& step, const StepKey& key) const {
  if (!enabled_) return std::nullopt;
  const fs::path p = dir_ / (step + ".json");
  std::ifstream in(p);
  if (!in) return std::nullopt;
  try {
    nlohmann::json j = nlohmann::json::parse(in);
    if (j.value("key", "") != key.hex()) {
      spdlog::info("pod: {}: saved with other inputs, recomputed", p.string());
      return std::nullopt;
    }
    return std::move(j["data"]);
  } catch (const std::exception& e) {
    spdlog::warn("pod: {}: unreadable ({}), recomputed", p.string(), e.what());
    return std::nullopt;
  }
}

void StepCache::save(const std::string& step, const StepKey& key, const nlohmann::json& data) const {
  if (!enabled_) return;
  const nlohmann::json j{{"step", step}, {"key", key.hex()}, {"data", data}};
  writeFileAtomically(dir_ / (step + ".json"), j.dump() + "\n");
}

void removeStaleTemporaries(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.find(".tmp.") == std::string::npos) continue;
    spdlog::info("pod: removing {} (left by a killed run)", e.path().string());
    fs::remove_all(e.path(), ec);
  }
}

}  // namespace michi::pod

namespace michi::pod {

StagedFolder::StagedFolder(fs::path final) : final_(std::move(final)) {
  staging_ = final_;
  staging_ += ".tmp." + std::to_string(::getpid());
  fs::remove_all(staging_);
  fs::create_directories(staging_);
}

StagedFolder::~StagedFolder() {
  std::error_code ec;
  if (!committed_) fs::remove_all(staging_, ec);
}

void StagedFolder::commit() {
  fs::path old = final_;
  old += ".old.tmp." + std::to_string(::getpid());
  std::error_code ec;
  if (fs::exists(final_)) fs::rename(final_, old);
  fs::rename(staging_, final_);
  committed_ = true;
  fs::remove_all(old, ec);
}

}  // namespace michi::pod
