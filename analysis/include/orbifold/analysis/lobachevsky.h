#pragma once
// Clausen's function Cl2 and the Lobachevsky function L(x) = -int_0^x log|2 sin t| dt = Cl2(2x)/2,
// the special function of the CETM energy (cetm_energy.h).
namespace orb {

/// Cl2(theta) = -int_0^theta log|2 sin(t/2)| dt; any real theta (2 pi periodic, odd). Absolute
/// error below 1e-15 on [0, 2 pi].
double clausen2(double theta);
/// The Lobachevsky function L(x) = Cl2(2x)/2 (pi periodic, odd; L(0) = L(pi/2) = L(pi) = 0).
double lobachevsky(double x);

}  // namespace orb
