#pragma once
// Process-wide allocator settings for the planner's executables.

namespace lgp {

/// Keeps the memory the process frees for its next allocations instead of handing it back to the
/// system at once (glibc: allocations up to 32 MiB come from the heap, M_MMAP_THRESHOLD, and the
/// heap is trimmed only above 256 MiB free, M_TRIM_THRESHOLD). Every level-1 solve allocates and
/// frees the same few buffers of 0.1-10 MB; with glibc's defaults they are mapped afresh for many
/// solves, and the page faults cost about 16% of a solve at 60-75 objects. Call once at program
/// start, before threads (the `lgp` and `lgp-workbench` mains do). A no-op without glibc.
/// Returns whether the settings were applied.
bool keepFreedMemory();

}  // namespace lgp
