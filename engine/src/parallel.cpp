#include "cvtmesh/engine/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task_arena.h>

namespace cvtmesh {

struct ThreadCensus::Impl {
  std::mutex mutex;
  std::set<std::thread::id> seen;
};

namespace {

std::atomic<ThreadCensus::Impl*> census{nullptr};

// Called once per chunk of work, not per index.
void count_this_thread() {
  if (ThreadCensus::Impl* c = census.load(std::memory_order_acquire)) {
    const std::lock_guard<std::mutex> lock(c->mutex);
    c->seen.insert(std::this_thread::get_id());
  }
}

}  // namespace

#ifndef CVTMESH_STD_THREADS

void parallel_for(std::size_t n, const std::function<void(std::size_t)>& body, std::size_t grain) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      count_this_thread();
                      for (std::size_t i = r.begin(); i != r.end(); ++i) body(i);
                    });
}

void parallel_invoke(const std::function<void()>& a, const std::function<void()>& b) {
  tbb::parallel_invoke([&] { count_this_thread(), a(); }, [&] { count_this_thread(), b(); });
}

#else

// The ThreadSanitizer build: ThreadSanitizer sees synchronisation only in
// instrumented code, and Debian's TBB is not, so its scheduler would make
// every hand-over of work look like a race. Here the same loops run on
// std::thread (chunks of `grain` taken from a shared counter), which it sees
// through, so that what it checks is cvtmesh's own code.

namespace {

// Runs work() on `threads` threads (this one included); rethrows the first exception.
void run_on_threads(int threads, const std::function<void()>& work) {
  std::exception_ptr error;
  std::mutex error_mutex;
  auto guarded = [&] {
    try {
      work();
    } catch (...) {
      const std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
    }
  };
  std::vector<std::thread> helpers;
  for (int t = 1; t < threads; ++t) helpers.emplace_back(guarded);
  guarded();
  for (std::thread& h : helpers) h.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace

void parallel_for(std::size_t n, const std::function<void(std::size_t)>& body, std::size_t grain) {
  grain = std::max<std::size_t>(grain, 1);
  const std::size_t chunks = (n + grain - 1) / grain;
  std::atomic<std::size_t> next{0};
  const int threads = static_cast<int>(std::min<std::size_t>(chunks, std::max(1, ThreadLimit::active())));
  run_on_threads(threads, [&] {
    for (std::size_t c; (c = next.fetch_add(1)) < chunks;) {
      count_this_thread();
      for (std::size_t i = c * grain; i < std::min(n, (c + 1) * grain); ++i) body(i);
    }
  });
}

void parallel_invoke(const std::function<void()>& a, const std::function<void()>& b) {
  std::atomic<int> next{0};
  run_on_threads(std::min(2, ThreadLimit::active()), [&] {
    for (int k; (k = next.fetch_add(1)) < 2;) {
      count_this_thread();
      (k == 0 ? a : b)();
    }
  });
}

#endif

ThreadCensus::ThreadCensus() : impl_(std::make_unique<Impl>()) { census.store(impl_.get(), std::memory_order_release); }

ThreadCensus::~ThreadCensus() { census.store(nullptr, std::memory_order_release); }

int ThreadCensus::threads() const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  return static_cast<int>(impl_->seen.size());
}

struct ThreadLimit::Impl {
  std::unique_ptr<tbb::global_control> control;
};

ThreadLimit::ThreadLimit(int threads) : impl_(std::make_unique<Impl>()) {
  if (threads > 0)
    impl_->control = std::make_unique<tbb::global_control>(
        tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
}

ThreadLimit::~ThreadLimit() = default;

int ThreadLimit::active() {
  return static_cast<int>(
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
}

}  // namespace cvtmesh
