#pragma once
// Extreme eigenvalues of a symmetric positive definite LinearSystem (Spectra's Lanczos): the
// largest from products K x, the smallest as 1 / the largest eigenvalue of K^-1, applied by the
// solves of the system's own factored LinearSystemSolver (no second factorization). Their ratio
// is the 2-norm condition number of the system actually solved, a conditioning estimate.
#include <string>
#include "orbifold/core/linear_solver.h"

namespace orb {

struct SpectrumOptions {
  int ncv = 20;               ///< Lanczos basis size (>= 3; capped at the system size)
  int max_restarts = 1000;    ///< Spectra's restarts per eigenvalue
  double tolerance = 1e-8;    ///< Spectra's relative tolerance of each eigenvalue
  bool valid(std::string* why) const;
};

struct SystemSpectrum {
  bool computed = false;      ///< false: not requested, or skipped (why in message)
  bool converged = false;     ///< both eigenvalues met the tolerance
  double lambda_min = 0, lambda_max = 0;
  double condition = 0;       ///< lambda_max / lambda_min
  int products = 0, solves = 0;  ///< operator applications: K x for lambda_max, K^-1 x for lambda_min
  double seconds = 0;
  std::string message;        ///< why not computed / not converged ("" if fine)
};

/// sys: the system as assembled (its matrices present; any form, real unknowns n), solver: the
/// same system set up (factored). Precondition: sys is symmetric positive definite. A system with
/// fewer than 2 unknowns comes back computed with its single eigenvalue (or not computed if empty).
/// Throws InputError (bad options, solver set up for another size), SolverError from the solves.
SystemSpectrum system_spectrum(const LinearSystem& sys, LinearSystemSolver& solver, const SpectrumOptions& o = {});

}  // namespace orb
