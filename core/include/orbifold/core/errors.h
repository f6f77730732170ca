#pragma once
// Two error tiers (see README "Errors"):
//  * typed exceptions derived from orb::Error for anything a user can cause (bad files, bad meshes,
//    bad cone lists, bad JSON, solver failure on a valid-looking input);
//  * ORB_ASSERT for invariants only a bug can break; it throws orb::InternalError (always on).
#include <stdexcept>
#include <string>

namespace orb {

/// Base of every exception orbifold throws on purpose. what() is one line naming the problem.
class Error : public std::runtime_error {
public:
  explicit Error(const std::string& msg) : std::runtime_error(msg) {}
};
/// A file could not be read or written, or is malformed (message carries file:line or byte offset).
class IOError : public Error { using Error::Error; };
/// The mesh is unusable for the request (non-manifold, wrong topology, degenerate, NaN...).
class MeshError : public Error { using Error::Error; };
/// Bad cone / corner list, bad group name, bad option value.
class InputError : public Error { using Error::Error; };
/// Bad experiment or group JSON (message carries the key path).
class ConfigError : public Error { using Error::Error; };
/// Factorization or solve failed, or the residual is above the accepted bound.
class SolverError : public Error { using Error::Error; };
/// A broken internal invariant: a bug in orbifold, never the user's fault.
class InternalError : public Error { using Error::Error; };

[[noreturn]] void assertion_failed(const char* cond, const char* file, int line, const std::string& msg);

}  // namespace orb

#define ORB_ASSERT(cond, msg)                                                        \
  do {                                                                               \
    if (!(cond)) ::orb::assertion_failed(#cond, __FILE__, __LINE__, (msg));         \
  } while (0)
