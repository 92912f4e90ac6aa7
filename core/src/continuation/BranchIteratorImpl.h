#pragma once
// Private state of ContinuationIterator, shared by its step loop (ContinuationIterator.cpp)
// and its event detection/location (BranchEvents.cpp).

#include <atomic>
#include <memory>
#include <vector>

#include "spinscape/core/continuation/ArcCorrector.h"
#include "spinscape/core/continuation/AugmentedSystems.h"
#include "spinscape/core/continuation/ContinuationIterator.h"
#include "spinscape/core/continuation/EventLocator.h"
#include "spinscape/core/continuation/Stability.h"

namespace spinscape::core::continuation {

/// Test-function values at one point, compared between consecutive points.
struct PointTests {
    bool valid = false;
    bool at_start = false;      ///< the Newton-corrected start: events may sit on it
    double fold = 0.0;          ///< tangent's parameter component (LP)
    double branch = 0.0;        ///< det [F f_lambda; t^T] (BP)
    int unstable_complex = 0;   ///< complex pairs in the right half plane (HB)
    int unstable_real = 0;
    int critical_complex = 0;   ///< complex pairs on the imaginary axis (HB at this point)
};

/// One segment (stepper's point -> candidate) under test, and what was found on it: at its
/// first point (a start on a special point), inside (located on the arc), at its end point.
struct Segment {
    const PointTests& next;
    const Vector& u_next;
    double sigma_end = 0.0;
    Vector u_prev, t_prev;
    std::vector<SpecialPoint> at_prev, inside, at_next;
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
    int computed_points = 0; // points from steps (max_steps), not inserted special points
    const std::atomic<bool>* external_cancel = nullptr;
    std::atomic<bool> cancel_requested{false};

    Impl(ContinuationProblem p, ContinuationOptions o);
    const std::atomic<bool>* cancelFlag() const {
        return external_cancel != nullptr ? external_cancel : &cancel_requested;
    }
    bool cancelled() const;
    StepOutcome start();
    /// Tangent and bordered determinant at the corrected start (det = 0 at a start on a BP).
    bool startTangent(Vector& t, double& det);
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
    void detectFold(Segment& seg);
    void detectBranchPoint(Segment& seg);
    void detectHopf(Segment& seg);
    /// A special point the segment's first (at_prev) or last point is itself.
    SpecialPoint atPoint(SpecialPointType type, const Segment& seg, bool at_prev, double psi);
    /// A located point on the segment, sorted into seg by where it lies.
    void addLocated(Segment& seg, SpecialPoint sp);
    /// HB at the segment's first or last point if it has a pair +-i omega on the axis.
    bool hopfAtPoint(Segment& seg, bool at_prev);
    /// The zero of psi between the segment's ends (Locate), or the end with smaller |psi|.
    LocatedZero locateSegment(const Segment& seg, double psi_a, double psi_b, const ArcTestFunction& psi);
    bool inSegment(const Segment& seg, const Vector& u);
    SpecialPoint locatedPoint(SpecialPointType type, const Segment& seg, const LocatedZero& z,
                              const Vector& u);
    /// Special point skeleton at u with eigenvalues, stability and tangent filled in.
    SpecialPoint describe(SpecialPointType type, const Vector& u);
    /// BP: the second null direction of [F, f_lambda] at u, orthogonal (scaled) to t.
    Vector branchDirection(const Vector& u, const Vector& t);
    /// Appends the special points of one segment (those inside it are inserted as points of
    /// their own, before the segment's end point is recorded) and gives each its point index.
    void placeSpecialPoints(Segment& seg);
    bool isOutside(const Vector& u, std::string& detail);
};

}  // namespace spinscape::core::continuation
