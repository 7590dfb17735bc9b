// UMFPACK allocates and frees its workspace on every factorisation (CHOLMOD likely too; not
// measured). glibc serves such blocks by fresh mmaps (or trims them off the heap on free), so each
// factorisation faults in and zeroes its pages again: 2.8x the time of the whole direct step on the
// hydrostatic column (docs/findings/direct_solve.md#allocator). This keeps freed blocks of up to
// 32 MiB in the heap.
#pragma once

namespace gsph::reference {

// Process-wide (glibc mallopt), once; later calls do nothing.
void keep_factorization_workspace_in_heap();

}  // namespace gsph::reference
