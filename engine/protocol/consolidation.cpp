#include "engine/protocol/consolidation.hpp"

#include <cmath>
#include <fmt/core.h>
#include <stdexcept>

namespace triaxcal::engine {

std::uint64_t consolidation_contact_patience(double crossing_distance, double max_speed, double dt) {
  if (!(crossing_distance > 0.0) || !(max_speed > 0.0) || !(dt > 0.0))
    throw std::logic_error("consolidation_contact_patience: distance, speed and time step must be positive");
  return static_cast<std::uint64_t>(std::ceil(crossing_distance / (max_speed * dt)));
}

ConsolidationMonitor::ConsolidationMonitor(std::vector<std::string> wall_names, ConsolidationCriteria criteria)
    : names_(std::move(wall_names)),
      criteria_(std::move(criteria)),
      sum_(names_.size(), 0.0),
      steps_without_contact_(names_.size(), 0) {
  if (criteria_.contact_patience.size() != names_.size() || criteria_.window_steps < 1)
    throw std::logic_error("ConsolidationMonitor: one contact patience per wall and a positive window");
}

ConsolidationMonitor::State ConsolidationMonitor::add_step(const std::vector<WallReading>& walls) {
  if (state_ != State::running) return state_;
  if (walls.size() != names_.size()) throw std::logic_error("ConsolidationMonitor: one reading per wall");
  for (std::size_t w = 0; w < names_.size(); ++w) {
    const WallReading& r = walls[w];
    sum_[w] += r.stress;
    steps_without_contact_[w] = r.contacts > 0 ? 0 : steps_without_contact_[w] + 1;
    std::string why;
    if (steps_without_contact_[w] > criteria_.contact_patience[w])
      why = fmt::format("has touched no particle for {} steps, longer than a wall at boundary.servo_max_speed_m_s "
                        "takes to cross the specimen",
                        steps_without_contact_[w]);
    else if (!(r.crossing_distance > 0.0))
      why = "has moved across the whole specimen";
    if (!why.empty()) {
      state_ = State::unreachable;
      reason_ = fmt::format(
          "{} {}: no particle is in its way to carry sigma3 (too few particles for the cell, or for "
          "boundary.lateral_rings: a ring band thinner than the particles' radius holds no particle centre)",
          names_[w], why);
      return state_;
    }
  }
  if (++in_window_ < criteria_.window_steps) return state_;

  const double target = criteria_.target_stress;
  window_means_.assign(names_.size(), 0.0);
  bool within = true;
  // Every wall, fixed ones included: a box's fixed walls must balance too.
  for (std::size_t w = 0; w < names_.size(); ++w) {
    window_means_[w] = sum_[w] / static_cast<double>(in_window_);
    if (std::abs(window_means_[w] - target) > criteria_.tolerance * target) within = false;
    sum_[w] = 0.0;
  }
  in_window_ = 0;
  ++windows_done_;
  good_windows_ = within ? good_windows_ + 1 : 0;
  if (good_windows_ >= 2) state_ = State::consolidated;
  return state_;
}

std::string ConsolidationMonitor::window_means_text() const {
  if (window_means_.empty()) return " none yet";
  std::string text;
  for (std::size_t w = 0; w < names_.size(); ++w) text += fmt::format(" {}={:.1f}kPa", names_[w], window_means_[w] / 1e3);
  return text;
}

}  // namespace triaxcal::engine
