#pragma once
// Whether this process may hold OpenMP worker threads. CHOLMOD's supernodal factorization and the
// multigrid kernels run OpenMP parallel regions; GNU libgomp keeps their threads for the next
// region, and they do not survive fork(): a forked child that enters a parallel region waits for
// them forever. Code that forks workers (the sweep) asks here first and runs in-process instead.

namespace orb {

/// Called before code that may start OpenMP threads (any CHOLMOD factorization, AMG setup).
void note_openmp_may_have_started();
/// True once note_openmp_may_have_started() ran in this process or in the parent it was forked from.
bool openmp_may_have_started();

}  // namespace orb
