#pragma once
// One named step of the network POD (pipeline of named steps, issue 10; GROOPS / Bernese BPE):
// its wall time and counts go into the result and to the log / progress line.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <string>

#include "pod/network_pod.hpp"

namespace michi::pod::detail {

// One named step: its wall time and counts into the result, logged.
class StepTimer {
 public:
  StepTimer(PodResult& r, std::string name, const PodProgress& progress)
      : r_(r), progress_(progress), t0_(std::chrono::steady_clock::now()) {
    r_.steps.push_back({std::move(name), 0.0, false, {}});
    say(fmt::format("step {}: {}", r_.steps.size(), r_.steps.back().name));
  }
  ~StepTimer() {
    PodStep& s = r_.steps.back();
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    std::string counts;
    for (const auto& [k, v] : s.counts) counts += fmt::format(", {} {}", k, v);
    say(fmt::format("  {} done in {:.1f} s{}", s.name, s.seconds, counts));
  }
  void count(const std::string& k, double v) { r_.steps.back().counts[k] = v; }
  void cached() {
    r_.steps.back().cached = true;
    say("  " + r_.steps.back().name + ": inputs unchanged, restored from the saved step");
  }
  void say(const std::string& line) const {
    spdlog::info("pod: {}", line);
    if (progress_) progress_(line);
  }

 private:
  PodResult& r_;
  const PodProgress& progress_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace michi::pod::detail
