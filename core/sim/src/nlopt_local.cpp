#include "swingfree/sim/nlopt_local.hpp"

#include <cmath>
#include <exception>
#include <memory>

namespace swingfree::detail {

namespace {

struct CallbackContext {
  nlopt_opt opt{nullptr};
  const std::function<double(const double*)>* cost{nullptr};
  const std::function<bool()>* stop{nullptr};
  LocalOutcome* best{nullptr};
  std::exception_ptr error{};
};

double callback(unsigned n, const double* x, double* /*grad*/, void* data) {
  auto* ctx = static_cast<CallbackContext*>(data);
  try {
    const double f = (*ctx->cost)(x);
    if (f < ctx->best->cost) {
      ctx->best->cost = f;
      ctx->best->x.assign(x, x + n);
    }
    if ((*ctx->stop)()) nlopt_force_stop(ctx->opt);
    return f;
  } catch (...) {
    // Nothing may unwind through NLopt's C frames.
    ctx->error = std::current_exception();
    nlopt_force_stop(ctx->opt);
    return HUGE_VAL;
  }
}

struct OptDeleter {
  void operator()(nlopt_opt o) const { nlopt_destroy(o); }
};

}  // namespace

LocalOutcome minimize_in_unit_box(const LocalSearch& search, const std::vector<double>& x0,
                                  const std::function<double(const double*)>& cost,
                                  const std::function<bool()>& stop) {
  const unsigned n = static_cast<unsigned>(x0.size());
  LocalOutcome best;
  best.x = x0;
  best.cost = HUGE_VAL;
  std::unique_ptr<nlopt_opt_s, OptDeleter> opt(nlopt_create(search.algorithm, n));
  const std::vector<double> lo(n, 0.0), hi(n, 1.0), step(n, search.initial_step);
  nlopt_set_lower_bounds(opt.get(), lo.data());
  nlopt_set_upper_bounds(opt.get(), hi.data());
  nlopt_set_initial_step(opt.get(), step.data());
  nlopt_set_maxeval(opt.get(), search.max_evaluations);
  nlopt_set_xtol_rel(opt.get(), search.xtol_rel);
  nlopt_set_ftol_rel(opt.get(), search.ftol_rel);
  CallbackContext ctx{opt.get(), &cost, &stop, &best, {}};
  nlopt_set_min_objective(opt.get(), callback, &ctx);

  std::vector<double> x = x0;
  double f = HUGE_VAL;
  best.status = nlopt_optimize(opt.get(), x.data(), &f);
  if (ctx.error) std::rethrow_exception(ctx.error);
  return best;
}

std::string nlopt_status_text(nlopt_result status) {
  const char* s = nlopt_result_to_string(status);
  return s ? s : "UNKNOWN";
}

}  // namespace swingfree::detail
