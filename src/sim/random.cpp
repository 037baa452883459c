#include "sim/random.hpp"

#include <cmath>

namespace michi::sim {

std::uint64_t fnv1a64(std::string_view text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

Random::Random(std::uint64_t seed, std::string_view stream)
    : engine_(seed * 0x9E3779B97F4A7C15ull ^ fnv1a64(stream)) {}

double Random::uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

double Random::uniform(double a, double b) { return a + (b - a) * uniform(); }

double Random::normal() {
  if (hasSpare_) {
    hasSpare_ = false;
    return spare_;
  }
  double u1 = uniform();
  while (u1 <= 0.0) u1 = uniform();
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2.0 * M_PI * u2);
  hasSpare_ = true;
  return r * std::cos(2.0 * M_PI * u2);
}

long Random::integer(long lo, long hi) {
  const auto n = static_cast<std::uint64_t>(hi - lo + 1);
  return lo + static_cast<long>(engine_() % n);
}

double Random::sign() { return (engine_() & 1u) ? 1.0 : -1.0; }

}  // namespace michi::sim
