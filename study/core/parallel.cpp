#include "study/core/parallel.h"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace tribo::study {


int worker_count(int threads) {
    return std::max(1, threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency()));
}

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& job, const std::atomic<bool>* stop,
                  const std::function<void(std::size_t, std::size_t)>& on_done) {
    std::atomic<std::size_t> next{0};
    std::size_t done = 0;
    std::mutex lock;
    std::exception_ptr failure;
    auto worker = [&] {
        for (;;) {
            const std::size_t k = next++;
            if (k >= n || (stop && stop->load())) return;
            try {
                job(k);
            } catch (...) {
                std::lock_guard<std::mutex> g(lock);
                if (!failure) failure = std::current_exception();
                next = n;
                return;
            }
            std::lock_guard<std::mutex> g(lock);
            ++done;
            if (on_done) on_done(done, n);
        }
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < worker_count(threads); ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
}

}  // namespace tribo::study
