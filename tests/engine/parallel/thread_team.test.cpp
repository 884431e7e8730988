// The thread team that runs a step's loops: static blocks that cover every
// item once, jobs that run on every member, and sync() that orders phases.
#include "engine/parallel/thread_team.hpp"

#include <atomic>
#include <catch2/catch.hpp>
#include <numeric>
#include <vector>

using namespace triaxcal::engine;

TEST_CASE("static blocks cover every item once, in order, sizes within one", "[parallel]") {
  for (std::size_t n : {0u, 1u, 7u, 1000u, 1001u})
    for (int members : {1, 2, 3, 8}) {
      INFO(n << " items over " << members << " members");
      std::size_t next = 0, smallest = n, largest = 0;
      for (int m = 0; m < members; ++m) {
        const auto [begin, end] = block_of(n, m, members);
        CHECK(begin == next);
        next = end;
        smallest = std::min(smallest, end - begin);
        largest = std::max(largest, end - begin);
      }
      CHECK(next == n);
      CHECK(largest - smallest <= 1);
    }
}

TEST_CASE("a job runs once on every member, and sync orders its phases", "[parallel]") {
  for (int members : {1, 2, 3}) {
    INFO(members << " members");
    ThreadTeam team(members);
    REQUIRE(team.size() == members);
    const std::size_t n = 10007;
    std::vector<double> a(n, 0.0), b(n, 0.0);
    std::atomic<int> calls{0};
    // Many jobs in a row: each phase reads what other members wrote in the
    // phase before (b[i] needs a[n-1-i], written by another block).
    for (int round = 1; round <= 200; ++round) {
      team.run([&](int m) {
        ++calls;
        const auto [begin, end] = block_of(n, m, members);
        for (std::size_t i = begin; i < end; ++i) a[i] = static_cast<double>(round) * static_cast<double>(i);
        team.sync();
        for (std::size_t i = begin; i < end; ++i) b[i] = a[n - 1 - i];
      });
      if (round % 50 == 0)
        for (std::size_t i = 0; i < n; i += 97) REQUIRE(b[i] == static_cast<double>(round) * static_cast<double>(n - 1 - i));
    }
    CHECK(calls == 200 * members);
  }
}

TEST_CASE("a team needs at least one member", "[parallel]") {
  CHECK_THROWS(ThreadTeam(0));
}
