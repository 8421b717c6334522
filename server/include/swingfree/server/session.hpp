// One live session: a crane driven by a trainee, chunk by chunk, through the core simulator's
// stepper (the same integrator as every other run), with the whole history kept for reading back
// and scoring. Not thread-safe by itself: callers hold lock() around every use.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "swingfree/sim/crane_model.hpp"
#include "swingfree/sim/rate_profile.hpp"
#include "swingfree/sim/simulation_stepper.hpp"
#include "swingfree/sim/simulator.hpp"

namespace swingfree::server {

// Longest history of a session, in samples (the bound of POST /v1/simulate).
inline constexpr std::size_t kMaxSessionSamples = 100000;
// Longest chunk of one advance, s.
inline constexpr double kMaxAdvance_s = 1.0;

// What a session is created with. The JSON keeps the model and start as the client wrote them
// (a preset name or an object), for the request of the optimal maneuver.
struct SessionSpec {
  CraneModel model;
  StartConfiguration start;
  double sample_hz{100.0};
  nlohmann::json model_json;
  nlohmann::json start_json;
};

class Session {
 public:
  Session(std::string id, const SessionSpec& spec);

  std::unique_lock<std::mutex> lock() { return std::unique_lock(mutex_); }

  const std::string& id() const { return id_; }
  const SessionSpec& spec() const { return spec_; }
  const CraneModel& model() const { return spec_.model; }
  const StartConfiguration& start() const { return spec_.start; }
  double sample_hz() const { return spec_.sample_hz; }

  // Holds rates for n_samples sample intervals; the new samples are history() from the returned
  // index on. A diverged session stays where it diverged.
  std::size_t advance(const std::array<double, kAxisCount>& rates, std::size_t n_samples);

  // Samples from t = 0 up to, not including, the reached time (its sample needs the next rates).
  const std::vector<Sample>& history() const { return history_; }
  const std::vector<HeldRates>& commands() const { return commands_; }
  // The held commands as a command history, two knots per chunk (as a command CSV spells it).
  JointCommands joint_commands() const { return held_rate_commands(commands_, spec_.sample_hz); }
  // The crane at the reached time, the commands held so far having ended.
  Sample state() const { return stepper_.current(); }
  bool diverged() const { return diverged_; }

 private:
  std::mutex mutex_;
  std::string id_;
  SessionSpec spec_;
  SimulationStepper stepper_;
  std::vector<Sample> history_;
  std::vector<HeldRates> commands_;
  bool diverged_{false};
};

}  // namespace swingfree::server
