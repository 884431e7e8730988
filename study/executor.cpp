#include "study/executor.hpp"

#include "engine/protocol/triaxial_test.hpp"
#include "study/run_outcome.hpp"

namespace triaxcal::study {

Finished execute(const Job& job, const std::function<bool()>& cancelled) {
  using Clock = std::chrono::steady_clock;
  Finished f;
  f.key = job.run.key;
  f.packing_key = packing_key(job.run.spec);
  const auto t0 = Clock::now();
  engine::TriaxialOptions options;
  options.cancelled = cancelled;
  if (job.packing) {
    options.initial_packing = &*job.packing;
    options.from_cache = true;
  } else {
    options.on_prepared = [&](const engine::Packing& p) { f.prepared = p; };
  }
  try {
    f.outcome = to_outcome(engine::run_triaxial_test(job.run.spec, options));
    f.ok = true;
  } catch (const engine::RunCancelled&) {
    f.interrupted = true;
    f.error = "interrupted (Ctrl-C) while running";
  } catch (const std::exception& e) {
    f.error = e.what();
  }
  f.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return f;
}

ThreadExecutor::~ThreadExecutor() {
  for (auto& [key, t] : threads_)
    if (t.joinable()) t.join();
}

void ThreadExecutor::launch(Job job, const std::function<bool()>& cancelled) {
  const std::string key = job.run.key;
  threads_.emplace(key, std::thread([this, job = std::move(job), cancelled] {
                     Finished f = execute(job, cancelled);
                     std::lock_guard lock(mutex_);
                     finished_.push_back(std::move(f));
                     wake_.notify_one();
                   }));
}

std::vector<Finished> ThreadExecutor::wait(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  wake_.wait_for(lock, timeout, [&] { return !finished_.empty(); });
  std::vector<Finished> out(std::make_move_iterator(finished_.begin()), std::make_move_iterator(finished_.end()));
  finished_.clear();
  lock.unlock();
  for (const auto& f : out) {
    threads_.at(f.key).join();
    threads_.erase(f.key);
  }
  return out;
}

}  // namespace triaxcal::study
