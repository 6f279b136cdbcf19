// rangecast/detail/parallel.hpp: the one thread pool of rangecast: items
// handed out in order to whichever thread is free, per-worker state without
// locks, the first exception rethrown on the calling thread.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <stop_token>
#include <system_error>
#include <thread>
#include <vector>

namespace rangecast::detail {

/// The number of workers parallel_for uses for `count` items: `threads`
/// (0: one per core), but no more than there are items, and at least one.
inline unsigned worker_count(std::size_t count, unsigned threads) noexcept {
  const unsigned wanted = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
  return unsigned(std::max<std::size_t>(1, std::min<std::size_t>(wanted, count)));
}

/// Called with (items done, items in all): 64-bit, since an image of 2^20 x
/// 2^20 pixels has 2^32 tiles of 16 x 16.
using progress_callback = std::function<void(std::size_t, std::size_t)>;

/// Runs body(item, worker) for every item in [0, count), worker in
/// [0, worker_count(count, threads)), so that per-worker accumulators need
/// no lock. The calling thread works too and, if progress is set, calls
/// progress(items done, count) after each of its items and once at the end.
/// If the system refuses a thread, fewer run (the result is the same). The
/// first exception of any body stops the others and is rethrown here. Once
/// `stop` is requested no item starts (those running finish): false if
/// some item did not run, and then the items that ran are those below the
/// first that did not (items are handed out in order).
template <class Body>
bool parallel_for(std::size_t count, unsigned threads, Body&& body,
                  const progress_callback& progress = {}, std::stop_token stop = {}) {
  const unsigned workers = worker_count(count, threads);
  std::atomic<std::size_t> next{0}, done{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto work = [&](unsigned worker, bool reports) {
    try {
      for (std::size_t item; !stop.stop_requested() && (item = next.fetch_add(1)) < count;) {
        body(item, worker);
        const std::size_t finished = ++done;
        if (reports) progress(finished, count);
      }
    } catch (...) {
      const std::lock_guard lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      next = count; // the others stop after their current item
    }
  };
  std::vector<std::thread> pool;
  try {
    for (unsigned w = 1; w < workers; ++w)
      pool.emplace_back(work, w, false);
  } catch (const std::system_error&) {
  }
  work(0, bool(progress));
  for (auto& t : pool)
    t.join();
  if (failure) std::rethrow_exception(failure);
  const bool complete = done == count;
  if (progress && complete) progress(count, count);
  return complete;
}

} // namespace rangecast::detail
