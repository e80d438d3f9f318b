// How the process hands freed memory back to the kernel.
#pragma once

namespace app {

/// Keeps freed memory in the process for reuse instead of returning it to the
/// kernel at once. Cuts, normal tables and planar regions of large
/// components allocate and free megabytes per operation; with glibc's
/// defaults (a threshold that moves with the history of the process) those
/// arrays are often unmapped when freed and faulted in again, page by page,
/// on the next operation, where a page fault can cost more than the
/// arithmetic (docs/performance.md). Call once, first thing in main().
/// No-op without glibc.
void keep_freed_memory_for_reuse();

}  // namespace app
