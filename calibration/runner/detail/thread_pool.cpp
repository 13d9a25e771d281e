#include "calibration/runner/detail/dispatch.hpp"

#include <pthread.h>
#include <csignal>

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <vector>

namespace ricecal::calibration::detail {
namespace {

class ThreadPool final : public Dispatch {
 public:
  explicit ThreadPool(int threads) {
    for (int i = 0; i < threads; ++i) threads_.emplace_back([this] { work(); });
  }
  ~ThreadPool() override {
    {
      std::lock_guard lock(mutex_);
      quit_ = true;
    }
    job_ready_.notify_all();
    for (auto& t : threads_) t.join();
  }

  int capacity() const override { return static_cast<int>(threads_.size()); }

  void start(const Job& job) override {
    {
      std::lock_guard lock(mutex_);
      jobs_.push_back(job);
    }
    job_ready_.notify_one();
  }

  std::optional<Finished> collect(std::chrono::milliseconds wait) override {
    std::unique_lock lock(mutex_);
    if (!done_ready_.wait_for(lock, wait, [&] { return !done_.empty(); })) return std::nullopt;
    Finished f = std::move(done_.front());
    done_.pop_front();
    return f;
  }

 private:
  void work() {
    sigset_t block;
    sigemptyset(&block);
    sigaddset(&block, SIGINT);
    sigaddset(&block, SIGTERM);
    sigaddset(&block, SIGUSR1);
    pthread_sigmask(SIG_BLOCK, &block, nullptr);
    for (;;) {
      Job job;
      {
        std::unique_lock lock(mutex_);
        job_ready_.wait(lock, [&] { return quit_ || !jobs_.empty(); });
        if (quit_) return;
        job = jobs_.front();
        jobs_.pop_front();
      }
      Finished f{job.id, execute_run(*job.simulator, *job.settings, job.seed)};
      {
        std::lock_guard lock(mutex_);
        done_.push_back(std::move(f));
      }
      done_ready_.notify_one();
    }
  }

  std::mutex mutex_;
  std::condition_variable job_ready_, done_ready_;
  std::deque<Job> jobs_;
  std::deque<Finished> done_;
  bool quit_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace

std::unique_ptr<Dispatch> make_thread_pool(int threads) { return std::make_unique<ThreadPool>(threads); }

}  // namespace ricecal::calibration::detail
