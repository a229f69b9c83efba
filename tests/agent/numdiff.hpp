#pragma once
// Five-point central differences: first derivative error h^4 |f^(5)|/30, second h^4 |f^(6)|/90,
// plus roundoff ~ eps |f| / h (first) and ~ 3 eps |f| / h^2 (second).
#include <type_traits>

namespace swarmsim::test {

template <class F>
auto d1(F&& f, double t, double h) {
  using T = std::decay_t<decltype(f(t))>;
  const T r = (-f(t + 2 * h) + 8.0 * f(t + h) - 8.0 * f(t - h) + f(t - 2 * h)) / (12.0 * h);
  return r;
}

template <class F>
auto d2(F&& f, double t, double h) {
  using T = std::decay_t<decltype(f(t))>;
  const T r = (-f(t + 2 * h) + 16.0 * f(t + h) - 30.0 * f(t) + 16.0 * f(t - h) - f(t - 2 * h)) / (12.0 * h * h);
  return r;
}

}  // namespace swarmsim::test
