#pragma once
// One background thread that runs one job at a time: the engine's concurrent
// tasks (engine.hpp) each own one, so a task's releases run in order and never
// overlap. A job's exception is kept and rethrown by wait() on the caller's
// thread.
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace terrace {

class Worker {
 public:
  Worker();
  ~Worker();  // waits for the job in hand, then stops the thread
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  // Hands the thread a job; the worker must be idle (wait() since the last one).
  void start(std::function<void()> job);
  // Blocks until the job in hand (if any) is done; rethrows its exception once.
  void wait();
  // As wait(), but drops the job's exception (destructors).
  void waitQuietly() noexcept;

 private:
  void loop();
  std::mutex mutex_;
  std::condition_variable cv_;
  std::function<void()> job_;
  bool busy_ = false, stop_ = false;
  std::exception_ptr error_;
  std::thread thread_;  // last: started once the members it uses exist
};

}  // namespace terrace
