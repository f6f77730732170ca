// Cl2 on [0, pi] from the series Cl2(t) = t - t log t + sum_n zeta(2n) / (n (2n+1)) t (t / 2pi)^2n
// (integrating log(2 sin(t/2)) = log t + log(sin(t/2) / (t/2)) term by term; the ratio of
// consecutive terms is at most 1/4 on [0, pi]); other arguments by periodicity and Cl2(2pi - t) = -Cl2(t).
#include "orbifold/analysis/lobachevsky.h"
#include <array>
#include <cmath>

namespace orb {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kTerms = 28;

/// c[n-1] = zeta(2n) / (n (2n + 1)).
const std::array<double, kTerms>& coefficients() {
  static const std::array<double, kTerms> c = [] {
    std::array<double, kTerms> a{};
    for (int n = 1; n <= kTerms; ++n) {
      double zeta;
      if (n == 1) zeta = kPi * kPi / 6;
      else if (n == 2) zeta = std::pow(kPi, 4) / 90;
      else if (n == 3) zeta = std::pow(kPi, 6) / 945;
      else if (n == 4) zeta = std::pow(kPi, 8) / 9450;
      else {
        zeta = 0;  // sum_k k^-2n; the tail beyond k = 60 is below 60^-9 < 1e-16
        for (int k = 60; k >= 1; --k) zeta += std::pow(static_cast<double>(k), -2.0 * n);
      }
      a[n - 1] = zeta / (n * (2.0 * n + 1));
    }
    return a;
  }();
  return c;
}

/// Cl2 on [0, pi].
double clausen_small(double t) {
  if (t == 0) return 0;
  const auto& c = coefficients();
  const double r2 = (t / (2 * kPi)) * (t / (2 * kPi));
  double s = 0, p = r2;
  for (int n = 0; n < kTerms; ++n) {
    s += c[n] * p;
    p *= r2;
  }
  return t - t * std::log(t) + t * s;
}

}  // namespace

double clausen2(double theta) {
  if (!std::isfinite(theta)) return theta;
  double t = std::fmod(theta, 2 * kPi);
  if (t < 0) t += 2 * kPi;
  return t <= kPi ? clausen_small(t) : -clausen_small(2 * kPi - t);
}

double lobachevsky(double x) { return 0.5 * clausen2(2 * x); }

}  // namespace orb
