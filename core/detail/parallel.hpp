#pragma once
// Loops over index ranges: plain on one thread (no OpenMP runtime call at
// all -- it costs microseconds per region, which dominates small scenes),
// OpenMP static or dynamic schedule otherwise. Each index is handled by one
// thread, so results never depend on the thread count. Ranges too short to
// share (no clumps, no bonds: n = 0) run inline too: an empty parallel region
// still costs a fork and a barrier.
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

}  // namespace ricecal::core::detail
