#pragma once

#ifdef __linux__
#include <pthread.h>
#include <sched.h>
#endif

namespace turmell::app {

// Below the GUI thread's priority, at the normal share of the CPU: the calling worker thread
// becomes batch work (Linux: SCHED_BATCH, per thread, inherited by the threads it starts), which
// never preempts the GUI thread when it wakes and is preempted by it, but is not starved by other
// processes. (nice +10 was: on a loaded 2-core machine the fit the user waits for got a few
// percent of a core, 0.45 s of CPU taking 4.7 s; see docs/gui.md, Speed.)
inline void runBelowGuiPriority() {
#ifdef __linux__
  static thread_local bool batch = false;
  if (!batch) {
    sched_param normal{};
    normal.sched_priority = 0;
    pthread_setschedparam(pthread_self(), SCHED_BATCH, &normal);
    batch = true;
  }
#endif
}

}  // namespace turmell::app
