#pragma once
// A fixed set of worker threads, one per parallel task, kept alive between runs so that a
// control tick pays no thread start-up. run() hands task(i) to worker i and returns when
// every worker is done. Optional pinning puts worker i on the i-th CPU the process may use
// (modulo their count).

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace dwmpc {

class WorkerPool {
 public:
  /// workers <= 1 runs tasks on the calling thread.
  WorkerPool(int workers, bool pin_to_cpus);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return workers_; }
  /// Runs task(0..size()-1) in parallel and waits. Tasks must not throw (the engine's
  /// tasks turn failures into statuses); an escaping exception terminates, by design.
  void run(const std::function<void(int)>& task);

 private:
  void loop(int index);
  int workers_;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int)>* task_ = nullptr;
  long generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
};

}  // namespace dwmpc
