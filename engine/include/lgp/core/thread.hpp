#pragma once
// Scheduling of the engine's background threads. The workbench runs the search, its evaluation
// workers and the refinement of levels 2 and 3 at a lower priority than its frames
// (search::Options::nice), so that on a machine with few cores the window stays smooth and the
// search takes what the frames leave; `lgp plan` keeps the default priority.

namespace lgp {

/// Sets the calling thread's niceness (Linux: per thread, 0 = normal .. 19 = lowest). Only lowers
/// it: a value below the current one is left alone (raising needs privileges). Returns false when
/// the system refused.
bool setThreadNice(int nice);

/// The calling thread's niceness.
int threadNice();

}  // namespace lgp
