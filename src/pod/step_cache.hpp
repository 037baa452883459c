#pragma once
// Saved step results of `michi pod` (issue 10: "each output saved so that a rerun starts from
// the first step whose inputs changed"; GROOPS and the Bernese BPE restart the same way). Each
// cached step is one file OUT/steps/<step>.json: {"key": K, "data": ...}. K hashes the step's
// inputs: the input files (name, size, modification time), the configuration sections the step
// reads (embedded default + the user file), the options, the binary (its size and time: a rebuilt
// michi recomputes) and the key of the step before it, so that a change redoes the step and every
// step after it. Files are written to a temporary name and renamed; a file of another key, an
// unreadable one or a stale temporary of a killed run is ignored (and the temporary removed).
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace michi::pod {

// FNV-1a 64 over named parts; hex() is the key.
class StepKey {
 public:
  StepKey& add(const std::string& name, const std::string& value);
  StepKey& add(const std::string& name, double value);
  // name + size + modification time, or "absent".
  StepKey& file(const std::filesystem::path& p);
  StepKey& files(const std::vector<std::filesystem::path>& ps);
  // The YAML text of section `name` of the embedded default and of the user file (if any).
  StepKey& configSection(const std::string& name, const std::filesystem::path& userFile);
  // The running executable (size, modification time) and its version.
  StepKey& binary();
  std::string hex() const;

 private:
  std::uint64_t h_ = 14695981039346656037ull;
};

class StepCache {
 public:
  // dir: OUT/steps (created on the first save). enabled = false: nothing is read or written.
  StepCache(std::filesystem::path dir, bool enabled);
  // The data of `step` saved with `key`; nullopt if absent, of another key or unreadable.
  std::optional<nlohmann::json> load(const std::string& step, const StepKey& key) const;
  // Saves atomically (temporary name, then rename).
  void save(const std::string& step, const StepKey& key, const nlohmann::json& data) const;
  bool enabled() const { return enabled_; }

 private:
  std::filesystem::path dir_;
  bool enabled_;
};

// Removes the temporary files ("NAME.tmp.PID", core/atomic_file) that a killed run left in dir.
void removeStaleTemporaries(const std::filesystem::path& dir);

}  // namespace michi::pod

namespace michi::pod {

// A folder of products that appears whole or not at all: files are written into a staging
// folder beside it ("NAME.tmp.PID") and commit() puts it in the place of the old one (the old
// one renamed to "NAME.old.tmp.PID" and removed). A run killed before commit() leaves the old
// folder untouched; one killed within commit() leaves no folder. Either way the next run removes
// the staging folders (removeStaleTemporaries of the parent).
class StagedFolder {
 public:
  explicit StagedFolder(std::filesystem::path final);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;
  const std::filesystem::path& staging() const { return staging_; }
  void commit();

 private:
  std::filesystem::path final_, staging_;
  bool committed_ = false;
};

}  // namespace michi::pod
