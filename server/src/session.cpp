#include "swingfree/server/session.hpp"

#include <utility>

namespace swingfree::server {

Session::Session(std::string id, const SessionSpec& spec)
    : id_(std::move(id)), spec_(spec), stepper_(spec_.model, spec_.start, spec_.sample_hz) {}

std::size_t Session::advance(const std::array<double, kAxisCount>& rates, std::size_t n_samples) {
  const std::size_t first = history_.size();
  if (diverged_ || n_samples == 0) return first;
  const std::size_t k0 = stepper_.sample_index();
  SampleCollector append(history_);
  diverged_ = stepper_.advance(rates, n_samples, append) == SimulationStatus::diverged;
  commands_.push_back({k0, k0 + n_samples, rates});
  return first;
}

}  // namespace swingfree::server
