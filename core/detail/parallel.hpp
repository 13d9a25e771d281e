#pragma once
// Loops over index ranges: plain on one thread (no OpenMP runtime call at
// all -- it costs microseconds per region, which dominates small scenes),
// OpenMP static or dynamic schedule otherwise. Each index is handled by one
// thread, so results never depend on the thread count. Ranges too short to
// share (no clumps, no bonds: n = 0) run inline too: an empty parallel region
// still costs a fork and a barrier.
#include <algorithm>

constexpr int kMinParallelRange = 64;
namespace ricecal::core::detail {

template <typename F>
void for_each_index(int threads, int n, F&& f) {
  if (threads <= 1 || n < kMinParallelRange) {
    for (int i = 0; i < n; ++i) f(i);
    return;
  }
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int i = 0; i < n; ++i) f(i);
}

template <typename F>
void for_each_index_dynamic(int threads, int n, F&& f) {
  if (threads <= 1 || n < kMinParallelRange) {
    for (int i = 0; i < n; ++i) f(i);
    return;
  }
#pragma omp parallel for num_threads(threads) schedule(dynamic, 256)
  for (int i = 0; i < n; ++i) f(i);
}

// f(begin, end) over [0, n) in chunks of `chunk` indices, one chunk per call;
// chunks are shared out statically, so each index is handled by one thread.
template <typename F>
void for_each_chunk(int threads, int n, int chunk, F&& f) {
  const int chunks = (n + chunk - 1) / chunk;
  if (threads <= 1 || chunks < 2 * threads) {
    for (int c = 0; c < chunks; ++c) f(c * chunk, std::min(n, (c + 1) * chunk));
    return;
  }
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int c = 0; c < chunks; ++c) f(c * chunk, std::min(n, (c + 1) * chunk));
}

}  // namespace ricecal::core::detail
