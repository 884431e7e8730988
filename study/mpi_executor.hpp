#pragma once
// Runs across machines: `mpirun -n K triaxcal run DESIGN.toml`. Rank 0 is
// the runner and the database's only writer; ranks 1..K-1 are workers that
// each run one simulation at a time and send back what they measured. The
// database is then the same as a threaded run's, run for run, because each
// run is a pure function of its inputs.
#include "study/executor.hpp"

namespace triaxcal::study {

// True when this process was started by mpirun with more than one rank.
bool launched_by_mpirun();

// RAII for MPI_Init/MPI_Finalize.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
};

// Rank 0's view of the workers.
class MpiExecutor final : public Executor {
 public:
  explicit MpiExecutor(const MpiSession& session);
  ~MpiExecutor() override;  // tells every worker to stop
  [[nodiscard]] int capacity() const override { return static_cast<int>(busy_.size()); }
  [[nodiscard]] int in_flight() const override;
  void launch(Job job, const std::function<bool()>& cancelled) override;
  std::vector<Finished> wait(std::chrono::milliseconds timeout) override;

 private:
  std::vector<bool> busy_;  // per worker rank (index = rank - 1)
  bool cancel_sent_ = false;
  std::function<bool()> cancelled_;
};

// A worker rank's loop: run jobs until rank 0 says stop.
void run_mpi_worker(const MpiSession& session);

}  // namespace triaxcal::study
