// Classic fourth-order Runge-Kutta step for a fixed-size state (private to the core).
#pragma once

#include <array>
#include <cstddef>

namespace swingfree::detail {

// x <- x + h * (k1 + 2 k2 + 2 k3 + k4) / 6, with derivative(t, x, dx) filling dx.
template <std::size_t N, class Derivative>
void rk4_step(const Derivative& derivative, double t, double h, std::array<double, N>& x) {
  std::array<double, N> k1, k2, k3, k4, tmp;
  derivative(t, x, k1);
  for (std::size_t i = 0; i < N; ++i) tmp[i] = x[i] + 0.5 * h * k1[i];
  derivative(t + 0.5 * h, tmp, k2);
  for (std::size_t i = 0; i < N; ++i) tmp[i] = x[i] + 0.5 * h * k2[i];
  derivative(t + 0.5 * h, tmp, k3);
  for (std::size_t i = 0; i < N; ++i) tmp[i] = x[i] + h * k3[i];
  derivative(t + h, tmp, k4);
  for (std::size_t i = 0; i < N; ++i) x[i] += h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
}

}  // namespace swingfree::detail
