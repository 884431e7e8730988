#pragma once
// A fixed team of threads that runs one job on every member, for the
// engine's per-step loops. It replaces an OpenMP parallel region per loop:
// a step runs its loops as a few jobs whose phases are separated by sync(),
// instead of seven fork/joins, and a waiting member sleeps in the kernel
// (std::barrier waits on a futex after a short spin) instead of spinning,
// so a run with more threads than free cores does not starve the process
// that holds the other core. The wait policy is the program's own: no
// environment variable can make it spin.
//
// Work is split in contiguous static blocks (block_of), so which member
// computes an item never changes what is computed: every loop the engine
// runs on a team writes each item's own slot, and results are bitwise the
// same for any team size.
#include <barrier>
#include <cstddef>
#include <functional>
#include <thread>
#include <utility>
#include <vector>

namespace triaxcal::engine {

// [begin, end) of `member` of `members` when n items are split in
// contiguous blocks whose sizes differ by at most one (as OpenMP's
// schedule(static)).
inline std::pair<std::size_t, std::size_t> block_of(std::size_t n, int member, int members) {
  const auto m = static_cast<std::size_t>(members), t = static_cast<std::size_t>(member);
  const std::size_t base = n / m, extra = n % m;
  const std::size_t begin = t * base + (t < extra ? t : extra);
  return {begin, begin + base + (t < extra ? 1 : 0)};
}

class ThreadTeam {
 public:
  // `members` >= 1 counts the calling thread; members - 1 workers start.
  explicit ThreadTeam(int members);
  ~ThreadTeam();
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;

  [[nodiscard]] int size() const { return members_; }

  // Runs job(member) on every member (the caller is member 0) and returns
  // when all have finished. The job must not throw: a member that finds a
  // problem records it for the caller to raise after run() returns.
  void run(const std::function<void(int member)>& job);

  // Inside a job: returns when every member has reached it. Everything a
  // member wrote before it is visible to all after it.
  void sync();

 private:
  void work(int member);

  int members_;
  std::barrier<> start_, finish_, phase_;
  const std::function<void(int)>* job_ = nullptr;
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace triaxcal::engine
