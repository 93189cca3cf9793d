#include "engine/core/worker.hpp"

#include <exception>
#include <stdexcept>
#include <utility>

namespace terrace {

Worker::Worker() : thread_([this] { loop(); }) {}

Worker::~Worker() {
  waitQuietly();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void Worker::start(std::function<void()> job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (busy_) throw std::logic_error("worker: a job started before the last one was waited for");
    job_ = std::move(job);
    busy_ = true;
  }
  cv_.notify_all();
}

void Worker::wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait(lock, [this] { return !busy_; });
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void Worker::waitQuietly() noexcept {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait(lock, [this] { return !busy_; });
  error_ = nullptr;
}

bool Worker::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return busy_;
}

void Worker::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    cv_.wait(lock, [this] { return busy_ || stop_; });
    if (stop_ && !busy_) return;
    std::function<void()> job = std::move(job_);
    lock.unlock();
    std::exception_ptr error;
    try {
      job();
    } catch (...) {
      error = std::current_exception();
    }
    job = nullptr;  // what it captured goes before the caller hears it is done
    lock.lock();
    error_ = error;
    busy_ = false;
    cv_.notify_all();
  }
}

void SplitLoop::setSplit(bool split) {
  if (split && !worker_) worker_ = std::make_unique<Worker>();
  if (!split) worker_.reset();
}

void SplitLoop::run(int n, const std::function<void(int, int)>& body) {
  const int half = n / 2;
  if (!worker_ || half == 0) {
    body(0, n);
    return;
  }
  worker_->start([&body, half, n] { body(half, n); });
  try {
    body(0, half);
  } catch (...) {
    worker_->waitQuietly();
    throw;
  }
  worker_->wait();
}

void SplitLoop::runEach(int n, const std::function<void(int)>& body) {
  if (!worker_ || n < 2) {
    for (int i = 0; i < n; ++i) body(i);
    return;
  }
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  struct Failure {
    int index = -1;
    std::exception_ptr error;
  };
  const auto take = [&](Failure& f) {
    for (int i; !failed.load() && (i = next.fetch_add(1)) < n;) try {
        body(i);
      } catch (...) {
        f = {i, std::current_exception()};
        failed = true;
      }
  };
  Failure mine, theirs;
  worker_->start([&] { take(theirs); });
  take(mine);
  worker_->wait();
  if (mine.error && (!theirs.error || mine.index < theirs.index)) std::rethrow_exception(mine.error);
  if (theirs.error) std::rethrow_exception(theirs.error);
}

}  // namespace terrace
