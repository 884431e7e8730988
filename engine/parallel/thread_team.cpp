#include "engine/parallel/thread_team.hpp"

#include "engine/core/errors.hpp"

namespace triaxcal::engine {

ThreadTeam::ThreadTeam(int members)
    : members_(members),
      start_(members > 0 ? members : 1),
      finish_(members > 0 ? members : 1),
      phase_(members > 0 ? members : 1) {
  if (members < 1) throw InputError("thread count must be at least 1");
  workers_.reserve(static_cast<std::size_t>(members - 1));
  for (int m = 1; m < members; ++m) workers_.emplace_back([this, m] { work(m); });
}

ThreadTeam::~ThreadTeam() {
  if (workers_.empty()) return;
  stopping_ = true;
  start_.arrive_and_wait();  // the barrier publishes stopping_ to the workers
  for (auto& w : workers_) w.join();
}

void ThreadTeam::work(int member) {
  for (;;) {
    start_.arrive_and_wait();
    if (stopping_) return;
    (*job_)(member);
    finish_.arrive_and_wait();
  }
}

void ThreadTeam::run(const std::function<void(int)>& job) {
  if (members_ == 1) {
    job(0);
    return;
  }
  job_ = &job;
  start_.arrive_and_wait();
  job(0);
  finish_.arrive_and_wait();
}

void ThreadTeam::sync() {
  if (members_ > 1) phase_.arrive_and_wait();
}

}  // namespace triaxcal::engine
