#include "skitter/anim/second_order_dynamics.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "skitter/anim/error.hpp"
#include "skitter/core/math.hpp"

namespace skitter::anim {
namespace {

// The double-precision counterpart of each value type: the exact step is evaluated in double and
// only the state is stored in float.
template <typename T>
struct Precise;
template <>
struct Precise<float> {
  using type = double;
};
template <>
struct Precise<glm::vec2> {
  using type = glm::dvec2;
};
template <>
struct Precise<glm::vec3> {
  using type = glm::dvec3;
};

template <typename T>
typename Precise<T>::type widen(const T& v) {
  return typename Precise<T>::type(v);
}

template <typename T>
T narrow(const typename Precise<T>::type& v) {
  return T(v);
}

template <typename T>
T zero() {
  return T(0.0f);
}

void check_method(DynamicsMethod method) {
  if (method != DynamicsMethod::kExact && method != DynamicsMethod::kSeed) {
    throw Error("SecondOrderDynamics: unknown DynamicsMethod " +
                std::to_string(static_cast<int>(method)));
  }
}

}  // namespace

template <typename T>
SecondOrderDynamics<T>::SecondOrderDynamics(const DynamicsParams& params, const T& initial,
                                            DynamicsMethod method)
    : params_(params),
      method_(method),
      value_(initial),
      velocity_(zero<T>()),
      previous_input_(initial) {
  check_method(method);
  if (!core::is_finite(initial)) {
    throw Error("SecondOrderDynamics: initial value must be finite");
  }
  set_params(params);
}

template <typename T>
T SecondOrderDynamics<T>::update(float dt, const T& x) {
  return advance(dt, x, nullptr);
}

template <typename T>
T SecondOrderDynamics<T>::update(float dt, const T& x, const T& x_velocity) {
  return advance(dt, x, core::is_finite(x_velocity) ? &x_velocity : nullptr);
}

template <typename T>
void SecondOrderDynamics<T>::reset(const T& value) {
  if (!core::is_finite(value)) {
    throw Error("SecondOrderDynamics::reset: value must be finite");
  }
  value_ = value;
  previous_input_ = value;
  velocity_ = zero<T>();
}

template <typename T>
void SecondOrderDynamics<T>::set_params(const DynamicsParams& params) {
  params.validate();
  params_ = params;
  coefficients_ = DynamicsCoefficients{};  // not ready: recomputed on the next update
  seed_k1_ = static_cast<float>(params.k1());
  seed_k2_ = static_cast<float>(params.k2());
  seed_k3_ = static_cast<float>(params.k3());
}

template <typename T>
T SecondOrderDynamics<T>::advance(float dt, const T& x_in, const T* x_velocity) {
  if (!(dt > 0.0f)) return value_;  // 0, negative or NaN: no time passes
  const T x = core::is_finite(x_in) ? x_in : previous_input_;
  if (method_ == DynamicsMethod::kSeed) {
    advance_seed_step(dt, x, x_velocity);
  } else {
    advance_exact_step(dt, x, x_velocity);
  }
  if (!core::is_finite(value_) || !core::is_finite(velocity_)) reset(x);
  return value_;
}

template <typename T>
void SecondOrderDynamics<T>::advance_exact_step(float dt, const T& x, const T* x_velocity) {
  if (!coefficients_.ready || coefficients_.dt != static_cast<double>(dt)) {
    coefficients_ = DynamicsCoefficients::exact(params_, dt);
  }
  using P = typename Precise<T>::type;
  const P end = widen(x);
  P start = widen(previous_input_);
  if (x_velocity != nullptr) start = end - widen(*x_velocity) * static_cast<double>(dt);
  P value = widen(value_);
  P velocity = widen(velocity_);
  advance_exact(coefficients_, start, end - start, value, velocity);
  value_ = narrow<T>(value);
  velocity_ = narrow<T>(velocity);
  previous_input_ = x;
}

template <typename T>
void SecondOrderDynamics<T>::advance_seed_step(float dt, const T& x, const T* x_velocity) {
  // The thesis's UpdateValues, line by line and in float (Unity's Vector3 is float).
  T xd;
  if (x_velocity == nullptr) {
    xd = (x - previous_input_) / dt;
    previous_input_ = x;
  } else {
    xd = *x_velocity;
  }
  value_ = value_ + dt * velocity_;
  velocity_ = velocity_ + dt * (x + seed_k3_ * xd - value_ - seed_k1_ * velocity_) / seed_k2_;
}

template class SecondOrderDynamics<float>;
template class SecondOrderDynamics<glm::vec2>;
template class SecondOrderDynamics<glm::vec3>;

}  // namespace skitter::anim
