#include "skitter/anim/dynamics_params.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "skitter/anim/error.hpp"

namespace skitter::anim {

double DynamicsParams::k1() const {
  return static_cast<double>(damping) / (std::numbers::pi * frequency_hz);
}

double DynamicsParams::k2() const {
  const double omega = 2.0 * std::numbers::pi * frequency_hz;
  return 1.0 / (omega * omega);
}

double DynamicsParams::k3() const {
  return static_cast<double>(response) * damping / (2.0 * std::numbers::pi * frequency_hz);
}

bool DynamicsParams::valid() const {
  return std::isfinite(frequency_hz) && frequency_hz > 0.0f && std::isfinite(damping) &&
         damping >= 0.0f && std::isfinite(response);
}

std::string DynamicsParams::invalid_reason() const {
  if (valid()) return {};
  std::ostringstream reason;
  if (!std::isfinite(frequency_hz) || !(frequency_hz > 0.0f)) {
    reason << "DynamicsParams: frequency_hz must be finite and > 0 (got " << frequency_hz << ")";
  } else if (!std::isfinite(damping) || !(damping >= 0.0f)) {
    reason << "DynamicsParams: damping must be finite and >= 0 (got " << damping << ")";
  } else if (!std::isfinite(response)) {
    reason << "DynamicsParams: response must be finite (got " << response << ")";
  }
  return reason.str();
}

void DynamicsParams::validate() const {
  if (!valid()) throw Error(invalid_reason());
}

const char* to_string(DynamicsMethod method) {
  switch (method) {
    case DynamicsMethod::kExact:
      return "exact";
    case DynamicsMethod::kSeed:
      return "seed";
  }
  return "unknown";
}

}  // namespace skitter::anim
