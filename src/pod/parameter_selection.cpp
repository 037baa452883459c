#include "pod/parameter_selection.hpp"

#include <fmt/format.h>
#include <fnmatch.h>

#include <cmath>
#include <stdexcept>

#include "core/error.hpp"

namespace michi::pod {

bool matchesPattern(const std::string& name, const std::string& pattern) {
  return fnmatch(pattern.c_str(), name.c_str(), 0) == 0;
}

std::vector<ParameterSigma> parseParameterSigmas(const std::vector<std::string>& items) {
  std::vector<ParameterSigma> out;
  for (const auto& item : items) {
    const auto eq = item.rfind('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
      throw Error(fmt::format("parameter sigma '{}': expected PATTERN=SIGMA, e.g. ECOM.*=3e-10",
                              item));
    ParameterSigma p;
    p.pattern = item.substr(0, eq);
    const std::string text = item.substr(eq + 1);
    try {
      std::size_t n = 0;
      p.sigma = std::stod(text, &n);
      if (n != text.size()) throw std::invalid_argument(text);
    } catch (const std::exception&) {
      throw Error(fmt::format("parameter sigma '{}': '{}' is not a number", item, text));
    }
    if (std::isnan(p.sigma))
      throw Error(fmt::format("parameter sigma '{}': '{}' is not a number", item, text));
    out.push_back(p);
  }
  return out;
}

double constraintSigma(const std::string& name, const std::vector<ParameterSigma>& sigmas,
                       const std::string& sat) {
  for (const auto& s : sigmas) {
    const auto colon = s.pattern.find(':');
    const bool match =
        colon == std::string::npos
            ? matchesPattern(name, s.pattern)
            : matchesPattern(sat, s.pattern.substr(0, colon)) &&
                  matchesPattern(name, s.pattern.substr(colon + 1));
    if (match) return s.sigma > 0.0 && std::isfinite(s.sigma) ? s.sigma : 0.0;
  }
  return 0.0;
}

int estimateMatching(force::ForceModelSet& forces, const std::vector<std::string>& patterns) {
  int n = 0;
  if (patterns.empty()) return 0;
  for (Eigen::Index i = 0; i < forces.parameterCount(); ++i) {
    auto& p = forces.parameter(i);
    for (const auto& pat : patterns)
      if (matchesPattern(p.name, pat)) {
        p.estimated = true;
        ++n;
        break;
      }
  }
  return n;
}

}  // namespace michi::pod
