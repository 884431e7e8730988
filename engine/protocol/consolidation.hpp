#pragma once
// Judges servo-controlled isotropic consolidation from the walls, step by
// step: consolidated once every wall's stress, averaged over a window, is
// within the tolerance of sigma3 in two successive windows; and hopeless,
// so the run stops at once with the reason, once a wall has touched no
// particle for longer than a wall at the servo's speed limit takes to cross
// the specimen, or has crossed it (a ring at the axis, platens meeting):
// nothing is there to carry its stress, as in a band of rings thinner than
// the particles' radius, which no particle centre can enter.
#include <cstdint>
#include <string>
#include <vector>

namespace triaxcal::engine {

struct ConsolidationCriteria {
  double target_stress = 0.0;  // sigma3 [Pa]
  double tolerance = 0.0;      // on |mean - sigma3| / sigma3 in a window
  long window_steps = 0;       // steps in one averaging window
  // Per wall: consecutive steps without a contact after which the run fails
  // (consolidation_contact_patience).
  std::vector<std::uint64_t> contact_patience;
};

// Steps a wall may go without contact: the steps a servo-controlled wall,
// moving towards the particles at `max_speed` [m/s] whenever it has no
// contact (servo.hpp), needs to travel `crossing_distance` [m], the whole
// way across the specimen, at time step `dt` [s]. A wall with a particle
// anywhere in its path has met it by then.
std::uint64_t consolidation_contact_patience(double crossing_distance, double max_speed, double dt);

class ConsolidationMonitor {
 public:
  enum class State { running, consolidated, unreachable };

  // What the monitor reads off one wall after a step.
  struct WallReading {
    double stress;             // [Pa], compressive positive
    int contacts;              // particles touching it
    double crossing_distance;  // left to cross the specimen [m] (TriaxialCell::crossing_distance)
  };

  ConsolidationMonitor(std::vector<std::string> wall_names, ConsolidationCriteria criteria);

  // One step's readings, in wall order. Returns the state after it; once it
  // is not `running` further steps change nothing.
  State add_step(const std::vector<WallReading>& walls);

  [[nodiscard]] State state() const { return state_; }
  // Averaging windows completed so far.
  [[nodiscard]] std::size_t windows_done() const { return windows_done_; }
  // Each wall's mean stress over the last complete window [Pa] (empty
  // before the first window ends).
  [[nodiscard]] const std::vector<double>& window_means() const { return window_means_; }
  // Why the run cannot consolidate (state unreachable), naming the wall.
  [[nodiscard]] const std::string& reason() const { return reason_; }
  // The last complete window's means as " name=123.4kPa ..." (or "none yet").
  [[nodiscard]] std::string window_means_text() const;

 private:
  std::vector<std::string> names_;
  ConsolidationCriteria criteria_;
  std::vector<double> sum_;
  std::vector<std::uint64_t> steps_without_contact_;
  std::vector<double> window_means_;
  long in_window_ = 0;
  std::size_t windows_done_ = 0;
  int good_windows_ = 0;
  State state_ = State::running;
  std::string reason_;
};

}  // namespace triaxcal::engine
