#include "spinscape/core/simulation/RungeKutta4.h"

#include "spinscape/core/Error.h"

namespace spinscape::core {

RungeKutta4::RungeKutta4(double dt) : dt_(dt) {
    if (!(dt > 0.0)) throw InputError("rk4: dt must be positive");
}

void RungeKutta4::reset(const OdeRhs& rhs, double t0, ConstVectorRef z0) {
    rhs_ = &rhs;
    const Eigen::Index n = rhs.dimension();
    t_ = t_prev_ = t0_ = t0;
    n_ = 0;
    z_ = z0;
    z_prev_ = z0;
    f_.resize(n);
    f_prev_.resize(n);
    k2_.resize(n);
    k3_.resize(n);
    k4_.resize(n);
    tmp_.resize(n);
    f_end_.resize(n);
    (*rhs_)(t_, z_, f_);
    f_end_ = f_;
    evaluations_ = 1;
    accepted_ = rejected_ = 0;
}

StepStatus RungeKutta4::step(double t_stop) {
    // Step ends on the uniform grid t0 + n dt, or on t_stop if that comes first.
    double t_next = t0_ + static_cast<double>(n_ + 1) * dt_;
    bool full = true;
    if (t_next > t_stop - 1e-12 * dt_) {
        full = t_next <= t_stop + 1e-12 * dt_;
        t_next = t_stop;
    }
    const double h = t_next - t_;
    // BACTM eq. 6.2; k1 = f_ is reused from the end of the previous step (same t, z).
    tmp_.noalias() = z_ + (0.5 * h) * f_;
    (*rhs_)(t_ + 0.5 * h, tmp_, k2_);
    tmp_.noalias() = z_ + (0.5 * h) * k2_;
    (*rhs_)(t_ + 0.5 * h, tmp_, k3_);
    tmp_.noalias() = z_ + h * k3_;
    (*rhs_)(t_next, tmp_, k4_);
    tmp_.noalias() = z_ + (h / 6.0) * (f_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
    evaluations_ += 3;
    if (!tmp_.allFinite()) return StepStatus::NonFinite;
    // New derivative at the step end: the next step's k1 and the Hermite end slope.
    (*rhs_)(t_next, tmp_, k2_);
    ++evaluations_;
    if (!k2_.allFinite()) return StepStatus::NonFinite;
    z_prev_.swap(z_);
    z_.swap(tmp_);
    f_prev_.swap(f_);
    f_.swap(k2_);
    f_end_ = f_;
    t_prev_ = t_;
    t_ = t_next;
    if (full) ++n_;
    else t0_ = t_, n_ = 0;  // a shortened step restarts the grid at t_stop
    ++accepted_;
    return StepStatus::Ok;
}

void RungeKutta4::interpolate(double t, VectorRef out) const {
    const double h = t_ - t_prev_;
    if (h <= 0.0) {
        out = z_;
        return;
    }
    const double s = (t - t_prev_) / h;
    const double h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s);
    const double h10 = s * (1.0 - s) * (1.0 - s);
    const double h01 = s * s * (3.0 - 2.0 * s);
    const double h11 = s * s * (s - 1.0);
    out = h00 * z_prev_ + (h10 * h) * f_prev_ + h01 * z_ + (h11 * h) * f_end_;
}

}  // namespace spinscape::core
