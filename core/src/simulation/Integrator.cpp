#include "spinscape/core/simulation/Integrator.h"

#include <cmath>

#include "spinscape/core/Error.h"
#include "spinscape/core/simulation/DormandPrince54.h"
#include "spinscape/core/simulation/RungeKutta4.h"

namespace spinscape::core {

IntegratorKind parseIntegratorKind(const std::string& text, const std::string& what) {
    if (text == "rk4") return IntegratorKind::RungeKutta4;
    if (text == "dp54" || text == "dp5" || text == "dopri5" || text == "rk45")
        return IntegratorKind::DormandPrince54;
    throw InputError(what + ": unknown integrator '" + text + "' (expected rk4 or dp54)");
}

std::string toString(IntegratorKind kind) {
    return kind == IntegratorKind::RungeKutta4 ? "rk4" : "dp54";
}

void IntegratorOptions::validate(const std::string& where) const {
    auto positive = [&](double v, const char* name) {
        if (!(v > 0.0) || !std::isfinite(v))
            throw InputError(where + ": " + name + " must be a positive finite number");
    };
    if (kind == IntegratorKind::RungeKutta4) {
        positive(dt, "dt");
        return;
    }
    positive(rtol, "rtol");
    positive(atol, "atol");
    positive(min_step, "min_step");
    if (!(max_step > 0.0)) throw InputError(where + ": max_step must be positive");
    if (max_step < min_step) throw InputError(where + ": max_step is below min_step (no step could be taken)");
    if (initial_step < 0.0 || !std::isfinite(initial_step))
        throw InputError(where + ": initial_step must be >= 0 (0 = automatic)");
}

std::unique_ptr<Integrator> makeIntegrator(const IntegratorOptions& options) {
    options.validate("integrator");
    if (options.kind == IntegratorKind::RungeKutta4)
        return std::make_unique<RungeKutta4>(options.dt);
    return std::make_unique<DormandPrince54>(options);
}

StepStatus integrateTo(const OdeRhs& rhs, const IntegratorOptions& options, double t0,
                       ConstVectorRef z0, double t1, Vector& z1, long* evaluations) {
    auto integrator = makeIntegrator(options);
    integrator->reset(rhs, t0, z0);
    StepStatus status = StepStatus::Ok;
    while (integrator->t() < t1 && status == StepStatus::Ok) status = integrator->step(t1);
    z1 = integrator->state();
    if (evaluations) *evaluations = integrator->evaluations();
    return status;
}

}  // namespace spinscape::core
