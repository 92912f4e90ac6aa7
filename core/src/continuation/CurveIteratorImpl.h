#pragma once
// Private state of CurveIterator, shared by its step loop (CurveIterator.cpp) and its
// codimension-two event detection and location (CurveEvents.cpp).

#include <atomic>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "spinscape/core/continuation/ArcCorrector.h"
#include "spinscape/core/continuation/AugmentedSystems.h"
#include "spinscape/core/continuation/CurveIterator.h"
#include "spinscape/core/continuation/EventLocator.h"
#include "spinscape/core/continuation/Stability.h"

namespace spinscape::core::continuation {

/// Test values at one curve point, compared between consecutive points.
struct CurveTests {
    static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    bool valid = false;
    bool at_start = false;  ///< the corrected start: events may sit on it
    double cp = kNaN, bt = kNaN, gh = kNaN, zh = kNaN;
    int unstable_complex = 0;
    int unstable_real = 0;
    int critical_complex = 0;  ///< pairs on the axis (ZH on a fold curve at this point)
};

/// One segment under test and what was found at its first point, inside it, at its end.
struct CurveSegment {
    const CurveTests& next;
    const Vector& u_next;
    double sigma_end = 0.0;
    Vector u_prev;
    std::vector<std::pair<SpecialPoint, CurvePoint>> at_prev, inside, at_next;
};

struct CurveIterator::Impl {
    CurveProblem problem;
    ContinuationOptions options;
    Direction direction = Direction::Forward;
    Eigen::Index n = 0, ip1 = 0, ip2 = 0;
    std::unique_ptr<FoldEquations> fold;
    std::unique_ptr<HopfEquations> hopf;
    CurveEquations* equations = nullptr;
    std::unique_ptr<ArcStepper> stepper;
    Vector weights, lo, hi, p_work;
    EigenvalueSolver eigen;
    Matrix F;
    Curve curve;
    CurveTests tests;
    double arclength = 0.0;
    int computed_points = 0;  ///< points from steps (max_steps), not inserted special points
    bool started = false, finished = false;
    bool at_bogdanov_takens = false;  ///< a Hopf curve started at a double zero (BT)
    StopReason reason = StopReason::None;
    const std::atomic<bool>* external_cancel = nullptr;
    std::atomic<bool> cancel_requested{false};

    Impl(CurveProblem p, ContinuationOptions o);
    bool cancelled() const {
        return cancel_requested.load() || (external_cancel != nullptr && external_cancel->load());
    }
    const std::atomic<bool>* cancelFlag() const {
        return external_cancel != nullptr ? external_cancel : &cancel_requested;
    }
    const Vector& paramsOf(const Vector& u);
    StepOutcome finish(StopReason why, const std::string& detail = {});
    /// Point data and test values at u; the corrector must be evaluated at u.
    CurvePoint describePoint(const Vector& u, CurveTests& t);
    std::size_t record(CurvePoint point, int iterations);
    StepOutcome start();
    StepOutcome advance();
    /// The first parameter or state bound crossed on the way to u_next, located on the bound
    /// (its unknown held there): false if none was crossed; `ok` false if it did not converge.
    bool locateBound(Vector& u_next, StopReason& why, std::string& note, bool& ok);

    // CurveEvents.cpp
    void detectEvents(const CurveTests& next, const Vector& u_next, double sigma_end);
    /// One scalar test: a zero at the start, at the segment's end, or a crossing inside.
    void scalarEvent(CurveSegment& seg, SpecialPointType type, double a, double b,
                     const std::function<double(const Vector&)>& test);
    void zeroHopfOnFold(CurveSegment& seg);
    SpecialPoint specialAt(SpecialPointType type, const Vector& u, const CurvePoint& cp);
    void pointEvent(CurveSegment& seg, SpecialPointType type, bool at_prev, double psi);
    void addEvent(CurveSegment& seg, SpecialPointType type, double psi_a, double psi_b,
                  const std::function<double(const Vector&)>& test);
    void placeSpecialPoints(CurveSegment& seg);
};

}  // namespace spinscape::core::continuation
