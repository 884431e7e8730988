#pragma once
// Where a study's runs execute: threads of this process, or the worker
// ranks of an MPI job. The runner hands out jobs and collects what comes
// back; only it touches the database.
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <condition_variable>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "engine/io/packing_io.hpp"
#include "results_db/results_db.hpp"
#include "study/design.hpp"

namespace triaxcal::study {

// A run handed to a worker.
struct Job {
  RunSpec run;
  std::optional<engine::Packing> packing;  // stored prepared specimen, when cached
};

// What a worker sends back.
struct Finished {
  std::string key;
  std::string packing_key;
  bool ok = false;
  bool interrupted = false;
  std::string error;
  results_db::RunOutcome outcome;
  std::optional<engine::Packing> prepared;  // a newly prepared specimen, for the cache
  double seconds = 0.0;
};

// Runs one job here and now (any thread).
Finished execute(const Job& job, const std::function<bool()>& cancelled);

class Executor {
 public:
  virtual ~Executor() = default;
  [[nodiscard]] virtual int capacity() const = 0;   // runs at once
  [[nodiscard]] virtual int in_flight() const = 0;
  virtual void launch(Job job, const std::function<bool()>& cancelled) = 0;
  // Runs finished since the last call; waits up to `timeout` for one.
  virtual std::vector<Finished> wait(std::chrono::milliseconds timeout) = 0;
};

// One thread per run in flight.
class ThreadExecutor final : public Executor {
 public:
  explicit ThreadExecutor(int workers) : workers_(workers) {}
  ~ThreadExecutor() override;
  [[nodiscard]] int capacity() const override { return workers_; }
  [[nodiscard]] int in_flight() const override { return static_cast<int>(threads_.size()); }
  void launch(Job job, const std::function<bool()>& cancelled) override;
  std::vector<Finished> wait(std::chrono::milliseconds timeout) override;

 private:
  int workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Finished> finished_;
  std::map<std::string, std::thread> threads_;  // by run key
};

}  // namespace triaxcal::study
