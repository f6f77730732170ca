#include "orbifold/core/errors.h"
#include <sstream>

namespace orb {
void assertion_failed(const char* cond, const char* file, int line, const std::string& msg) {
  std::ostringstream s;
  s << "internal error (please report): " << msg << " [" << cond << " at " << file << ":" << line << "]";
  throw InternalError(s.str());
}
}  // namespace orb
