#include "spinscape/core/simulation/DormandPrince54.h"

#include <algorithm>
#include <cmath>

namespace spinscape::core {
namespace {
// Dormand & Prince (1980) tableau; e = b5 - b4 for the error estimate; d for the dense
// output (Hairer, Norsett & Wanner, DOPRI5 routine CONTD5).
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                 a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247,
                 a64 = 49.0 / 176, a65 = -5103.0 / 18656;
constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192,
                 a75 = -2187.0 / 6784, a76 = 11.0 / 84;
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
                 e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;
constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                 d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                 d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
// PI controller constants of DOPRI5: beta = 0.04, exponent 1/5 - 0.75 beta.
constexpr double kBeta = 0.04, kExpo = 0.2 - kBeta * 0.75, kSafe = 0.9;
constexpr double kFacMin = 0.2, kFacMax = 10.0;  // step may shrink to 1/5 or grow to 10x
}  // namespace

DormandPrince54::DormandPrince54(const IntegratorOptions& options) : options_(options) {
    options_.validate("dp54");
}

void DormandPrince54::reset(const OdeRhs& rhs, double t0, ConstVectorRef z0) {
    rhs_ = &rhs;
    const Eigen::Index n = rhs.dimension();
    for (Vector* v : {&f_, &f_prev_, &k2_, &k3_, &k4_, &k5_, &k6_, &k7_, &y_new_, &tmp_, &err_,
                      &r1_, &r2_, &r3_, &r4_, &r5_})
        v->setZero(n);
    t_ = t_prev_ = t0;
    z_ = z0;
    z_prev_ = z0;
    r1_ = z_;
    (*rhs_)(t_, z_, f_);
    evaluations_ = 1;
    accepted_ = rejected_ = 0;
    err_old_ = 1e-4;
    last_rejected_ = false;
    h_ = options_.initial_step > 0.0 ? options_.initial_step : initialStep();
}

double DormandPrince54::initialStep() const {
    // Hairer's HINIT: h0 = 0.01 ||z|| / ||f||, refined by a second-derivative estimate.
    const Vector sc = options_.atol + options_.rtol * z_.array().abs();
    const double dnf = std::sqrt((f_.array() / sc.array()).square().mean());
    const double dny = std::sqrt((z_.array() / sc.array()).square().mean());
    double h = (dnf <= 1e-10 || dny <= 1e-10) ? 1e-6 : 0.01 * dny / dnf;
    h = std::min(h, options_.max_step);
    Vector y1 = z_ + h * f_;
    Vector f1(z_.size());
    (*rhs_)(t_ + h, y1, f1);
    const double der2 = std::sqrt(((f1 - f_).array() / sc.array()).square().mean()) / h;
    const double der = std::max(std::abs(der2), dnf);
    const double h1 = der <= 1e-15 ? std::max(1e-6, h * 1e-3) : std::pow(0.01 / der, 0.2);
    return std::min({100.0 * h, h1, options_.max_step});
}

double DormandPrince54::errorNorm() const {
    // RMS of the error relative to atol + rtol max(|z_old|, |z_new|) (Hairer II.4 eq. 4.11).
    const double n = static_cast<double>(z_.size());
    double sum = 0.0;
    for (Eigen::Index i = 0; i < z_.size(); ++i) {
        const double sc =
            options_.atol + options_.rtol * std::max(std::abs(z_[i]), std::abs(y_new_[i]));
        const double e = err_[i] / sc;
        sum += e * e;
    }
    return std::sqrt(sum / n);
}

StepStatus DormandPrince54::step(double t_stop) {
    const double t = t_;
    for (;;) {
        double h = std::min(h_, options_.max_step);
        bool last = false;
        if (t + h >= t_stop - 1e-14 * std::abs(t_stop)) {
            h = t_stop - t;
            last = true;
        }
        if (h < options_.min_step && !last) return StepStatus::StepUnderflow;
        const Vector& k1 = f_;
        tmp_.noalias() = z_ + h * a21 * k1;
        (*rhs_)(t + c2 * h, tmp_, k2_);
        tmp_.noalias() = z_ + h * (a31 * k1 + a32 * k2_);
        (*rhs_)(t + c3 * h, tmp_, k3_);
        tmp_.noalias() = z_ + h * (a41 * k1 + a42 * k2_ + a43 * k3_);
        (*rhs_)(t + c4 * h, tmp_, k4_);
        tmp_.noalias() = z_ + h * (a51 * k1 + a52 * k2_ + a53 * k3_ + a54 * k4_);
        (*rhs_)(t + c5 * h, tmp_, k5_);
        tmp_.noalias() = z_ + h * (a61 * k1 + a62 * k2_ + a63 * k3_ + a64 * k4_ + a65 * k5_);
        (*rhs_)(t + h, tmp_, k6_);
        y_new_.noalias() = z_ + h * (a71 * k1 + a73 * k3_ + a74 * k4_ + a75 * k5_ + a76 * k6_);
        (*rhs_)(t + h, y_new_, k7_);
        evaluations_ += 6;
        err_.noalias() = h * (e1 * k1 + e3 * k3_ + e4 * k4_ + e5 * k5_ + e6 * k6_ + e7 * k7_);
        const double err = errorNorm();
        if (!std::isfinite(err) || !k7_.allFinite()) {
            // NaN in a trial stage: shrink hard; only give up when the step underflows.
            h_ = h * kFacMin;
            ++rejected_;
            last_rejected_ = true;
            if (h_ < options_.min_step) return StepStatus::NonFinite;
            continue;
        }
        const double fac11 = std::pow(err, kExpo);
        if (err <= 1.0) {
            double fac = fac11 / std::pow(err_old_, kBeta) / kSafe;
            fac = std::clamp(fac, 1.0 / kFacMax, 1.0 / kFacMin);
            double h_new = h / fac;
            if (last_rejected_) h_new = std::min(h_new, h);  // no growth right after a reject
            err_old_ = std::max(err, 1e-4);
            prepareDenseOutput(h);
            z_prev_.swap(z_);
            z_.swap(y_new_);
            f_prev_.swap(f_);
            f_.swap(k7_);  // FSAL: k7 is F at the new point
            t_prev_ = t;
            t_ = last ? t_stop : t + h;
            if (!last || h_new > h_) h_ = h_new;
            ++accepted_;
            last_rejected_ = false;
            return StepStatus::Ok;
        }
        h_ = h / std::min(1.0 / kFacMin, fac11 / kSafe);
        ++rejected_;
        last_rejected_ = true;
    }
}

void DormandPrince54::prepareDenseOutput(double h) {
    // CONTD5: z(t + s h) = r1 + s (r2 + (1-s) (r3 + s (r4 + (1-s) r5))).
    r1_ = z_;
    r2_.noalias() = y_new_ - z_;
    r3_.noalias() = h * f_ - r2_;
    r4_.noalias() = r2_ - h * k7_ - r3_;
    r5_.noalias() = h * (d1 * f_ + d3 * k3_ + d4 * k4_ + d5 * k5_ + d6 * k6_ + d7 * k7_);
}

void DormandPrince54::interpolate(double t, VectorRef out) const {
    const double h = t_ - t_prev_;
    if (h <= 0.0) {
        out = z_;
        return;
    }
    const double s = (t - t_prev_) / h, s1 = 1.0 - s;
    out = r1_ + s * (r2_ + s1 * (r3_ + s * (r4_ + s1 * r5_)));
}

}  // namespace spinscape::core
