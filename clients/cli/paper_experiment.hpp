// The seed paper's 2x2 experiment (Method 1 = saturation avoided, Method 2 = saturation allowed;
// each optimized on ideal actuators and on the servo model) as requests, with the paper's
// published figures (Tables 4-7) to compare against. Used by `swingfree reproduce`.
#pragma once

#include <array>
#include <string>

#include "swingfree/plan/maneuver.hpp"

namespace swingfree::cli {

// Bounds on every axis' tf under which the paper's durations reproduce (docs/reproduction.md):
// the residual objective takes tf up to the bound.
inline constexpr double kMethod1MaxDuration_s = 5.9;
inline constexpr double kMethod2MaxDuration_s = 4.7;

// One column of the paper's Tables 4/6 and one row of its Tables 5/7.
struct PaperFigures {
  int figure;                  // Figs 5-8: joint accelerations and swing angles
  int parameter_table;         // 4 or 6
  int residual_table;          // 5 or 7
  double duration_s;           // the paper's total maneuver time
  std::array<double, 3> slew;  // tp1, tp2, tf in s
  std::array<double, 3> luff;
  double residual_tangential_pct;  // residual swing error fraction, on the servo model
  double residual_radial_pct;
};

struct ExperimentCase {
  std::string id;     // file-name friendly, e.g. "method2_ideal"
  std::string title;  // e.g. "Method 2, optimized on ideal actuators"
  Saturation saturation;
  bool optimized_on_servo;
  PaperFigures paper;
};

// The four cases in the paper's order (Figs 5, 6, 7, 8).
const std::array<ExperimentCase, 4>& paper_experiment_cases();

// The case's request: slew 0 -> 40 deg, luff 65 -> 35 deg, 1 m cable, objective residual, on
// paper-ideal or paper-servo, with its method's max_duration.
ManeuverRequest experiment_request(const ExperimentCase& c);

// The paper's own parameter column of the case as a plan for its request (distances fixed).
ManeuverPlan paper_plan(const ExperimentCase& c);

}  // namespace swingfree::cli
