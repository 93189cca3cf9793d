#pragma once
// One background thread that runs one job at a time: the engine's concurrent
// tasks (engine.hpp) each own one, so a task's releases run in order and never
// overlap. A job's exception is kept and rethrown by wait() on the caller's
// thread.
#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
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
  bool busy() const;

 private:
  void loop();
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::function<void()> job_;
  bool busy_ = false, stop_ = false;
  std::exception_ptr error_;
  std::thread thread_;  // last: started once the members it uses exist
};

// A loop over independent indices, split in two contiguous halves (run: the
// first on the caller's thread, the second on a worker) or handed out one at
// a time to both (runEach). Every index is computed by
// the same code whichever thread runs it and writes only its own results, so
// the output does not depend on the split (sums over indices are the caller's,
// in index order, after run()).
class SplitLoop {
 public:
  explicit SplitLoop(bool split = false) { setSplit(split); }
  void setSplit(bool split);
  bool split() const { return worker_ != nullptr; }
  // body(begin, end) over [0, n); the worker's exception is rethrown here.
  void run(int n, const std::function<void(int, int)>& body);
  // body(i) for every i in [0, n), both threads taking the next index as they
  // come free (jobs of unequal cost: put the dearest first). Once an index
  // throws, no new one starts; the lowest index's exception is rethrown here.
  void runEach(int n, const std::function<void(int)>& body);

 private:
  std::unique_ptr<Worker> worker_;
};

}  // namespace terrace
