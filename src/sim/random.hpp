#pragma once
// Seeded random numbers of the simulator, reproducible across platforms and threads: one
// std::mt19937_64 per stream (a station, the satellites, the a priori orbits), seeded from the
// run's seed and the stream's name (FNV-1a 64); uniform and normal deviates computed here
// (53-bit uniforms, Box-Muller) rather than by the library's distributions, whose algorithms
// the C++ standard leaves open.
#include <cstdint>
#include <random>
#include <string_view>

namespace michi::sim {

// FNV-1a 64-bit hash of a text (Fowler, Noll, Vo).
std::uint64_t fnv1a64(std::string_view text);

class Random {
 public:
  Random(std::uint64_t seed, std::string_view stream);
  double uniform();                       // [0, 1)
  double uniform(double a, double b);     // [a, b)
  double normal();                        // N(0, 1), Box-Muller
  long integer(long lo, long hi);         // [lo, hi], inclusive
  double sign();                          // +1 or -1

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool hasSpare_ = false;
};

}  // namespace michi::sim
