#pragma once
// Independent jobs on a pool of worker threads. Each job must touch only its own data; the
// first exception stops the pool and is rethrown to the caller. Which thread runs a job does not
// change its result, so the thread count never changes a number.
#include <atomic>
#include <cstddef>
#include <functional>

namespace tribo::study {

// threads <= 0: the hardware's. on_done(k_done, n) is called under a lock after each job.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& job,
                  const std::atomic<bool>* stop = nullptr,
                  const std::function<void(std::size_t, std::size_t)>& on_done = {});

int worker_count(int threads);

}  // namespace tribo::study
