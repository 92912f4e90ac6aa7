#pragma once
// Private state of ContinuationIterator, shared by its step loop (ContinuationIterator.cpp)
// and its event detection/location (BranchEvents.cpp).

#include <atomic>
#include <memory>

#include "spinscape/core/continuation/ArcCorrector.h"
#include "spinscape/core/continuation/AugmentedSystems.h"
#include "spinscape/core/continuation/ContinuationIterator.h"
#include "spinscape/core/continuation/Stability.h"

namespace spinscape::core::continuation {

/// Test-function values at one point, compared between consecutive points.
struct PointTests {
    bool valid = false;
    double fold = 0.0;          ///< tangent's parameter component (LP)
    double branch = 0.0;        ///< det [F f_lambda; t^T] (BP)
    int unstable_complex = 0;   ///< complex pairs in the right half plane (HB)
    int unstable_real = 0;
};

struct ContinuationIterator::Impl {
    ContinuationProblem problem;
    ContinuationOptions options;
    Direction direction = Direction::Forward;
    Eigen::Index n = 0, k = 0;
    Scaling scaling;
    Vector weights, lo, hi;
    std::unique_ptr<BranchEquations> equations;
    std::unique_ptr<ArcStepper> stepper;
    EigenvalueSolver eigen;
    Matrix F;
    Branch branch;
    bool started = false, finished = false, has_initial_tangent = false;
    StopReason reason = StopReason::None;
    Vector initial_tangent;
    PointTests tests;       // at the last recorded point
    double arclength = 0.0; // of the last recorded point
    const std::atomic<bool>* external_cancel = nullptr;
    std::atomic<bool> cancel_requested{false};

    Impl(ContinuationProblem p, ContinuationOptions o);
    const std::atomic<bool>* cancelFlag() const {
        return external_cancel != nullptr ? external_cancel : &cancel_requested;
    }
    bool cancelled() const;
    StepOutcome start();
    StepOutcome advance();
    StepOutcome finish(StopReason why, const std::string& detail = {});
    /// Eigenvalues and stability of F (from the corrector's last evaluation) into point.
    void computeStability(BranchPoint& point);
    /// Appends a point at u (stability from `evaluated` if given, else computed from the
    /// corrector's last evaluation, which must be at u); returns its index.
    std::size_t record(const Vector& u, const Vector& t, PointTests tests_here, int iterations,
                       BranchPoint* evaluated);
    /// Detects (and locates) events between the stepper's current point and its candidate.
    std::size_t detectEvents(const PointTests& next, const Vector& u_next, double sigma_end);
    /// Special point skeleton at u with eigenvalues, stability and tangent filled in.
    SpecialPoint describe(SpecialPointType type, const Vector& u);
    bool isOutside(const Vector& u, std::string& detail);
};

}  // namespace spinscape::core::continuation
