#include "class_parallel.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

// OpenBLAS's thread control, declared weak so that the library still links and runs with another BLAS
// (the functions are then null and the BLAS threading is left alone).
extern "C" {
int openblas_get_num_threads(void) __attribute__((weak));
void openblas_set_num_threads(int) __attribute__((weak));
}

namespace gpipm::learning {

namespace {

std::mutex& blas_mutex() {
  static std::mutex m;
  return m;
}
int blas_scope_count = 0;     // guarded by blas_mutex()
int saved_blas_threads = 1;  // guarded by blas_mutex()

bool have_openblas() { return openblas_set_num_threads != nullptr && openblas_get_num_threads != nullptr; }

}  // namespace

SingleThreadedBlas::SingleThreadedBlas() {
  if (!have_openblas()) return;
  const std::lock_guard<std::mutex> lock(blas_mutex());
  if (blas_scope_count++ == 0) {
    saved_blas_threads = openblas_get_num_threads();
    if (saved_blas_threads != 1) openblas_set_num_threads(1);
  }
}

SingleThreadedBlas::~SingleThreadedBlas() {
  if (!have_openblas()) return;
  const std::lock_guard<std::mutex> lock(blas_mutex());
  if (--blas_scope_count == 0 && saved_blas_threads != 1) openblas_set_num_threads(saved_blas_threads);
}

int class_workers(int count) {
  const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, std::min(count, hardware));
}

void for_each_class(int count, const std::function<void(int c, int worker)>& work) {
  const SingleThreadedBlas single_threaded_blas;
  const int workers = class_workers(count);
  if (workers <= 1) {
    for (int c = 0; c < count; ++c) work(c, 0);
    return;
  }
  std::atomic<int> next{0};
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(count));
  auto run = [&](int worker) {
    for (int c = next++; c < count; c = next++) {
      try {
        work(c, worker);
      } catch (...) {
        errors[static_cast<std::size_t>(c)] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> threads;
  for (int w = 1; w < workers; ++w) {
    try {
      threads.emplace_back(run, w);
    } catch (const std::system_error&) {
      break;  // no more threads available: the ones running (and this one) share the work
    }
  }
  run(0);
  for (std::thread& t : threads) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace gpipm::learning
