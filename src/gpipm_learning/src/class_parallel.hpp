#pragma once

// Private to gpipm_learning (not installed): runs the independent per-class work of the Laplace
// approximation (one n x n factorisation or product chain per class) on several threads.

#include <functional>

namespace gpipm::learning {

// While an instance lives, OpenBLAS (if it is the BLAS in use) runs every call on the calling thread:
// our threads split the work by class, and OpenBLAS's own idle threads, which spin for a while after
// each threaded call, would otherwise compete with them for the cores. The setting is process-wide;
// nested and concurrent scopes share one count, and the last one to end restores the previous setting.
class SingleThreadedBlas {
 public:
  SingleThreadedBlas();
  ~SingleThreadedBlas();
  SingleThreadedBlas(const SingleThreadedBlas&) = delete;
  SingleThreadedBlas& operator=(const SingleThreadedBlas&) = delete;
};

// Number of threads for_each_class(count, ...) uses: min(count, std::thread::hardware_concurrency()).
int class_workers(int count);

// Calls work(c, worker) for c = 0 .. count-1 on class_workers(count) threads; `worker` in
// [0, class_workers(count)) identifies the calling thread (for per-thread scratch space). The calls must
// be independent of each other (each writes only its own class's results), so the results do not depend
// on the thread count or order. Runs inside a SingleThreadedBlas scope. If some calls throw, the
// exception of the lowest class index is rethrown after all calls have finished.
void for_each_class(int count, const std::function<void(int c, int worker)>& work);

}  // namespace gpipm::learning
