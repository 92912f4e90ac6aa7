#pragma once
// The step loop of two-parameter fold / Hopf continuation; same contract as
// ContinuationIterator (one converged point per step, cancel between steps).

#include <atomic>
#include <functional>
#include <memory>

#include "spinscape/core/continuation/ContinuationIterator.h"
#include "spinscape/core/continuation/Curve.h"

namespace spinscape::core::continuation {

class CurveIterator {
public:
    /// Forward: the first free parameter increases at the start (if it moves at all); a Hopf
    /// curve started at a Bogdanov-Takens point (a double zero, e.g. a fold curve's BT):
    /// kappa = omega^2 increases, into Hopf points; Backward there follows the neutral saddles.
    /// The first step() corrects the start point onto the curve (or NotConverging).
    CurveIterator(CurveProblem problem, ContinuationOptions options,
                  Direction direction = Direction::Forward);
    ~CurveIterator();
    CurveIterator(CurveIterator&&) noexcept;
    CurveIterator& operator=(CurveIterator&&) noexcept;

    StepOutcome step();
    StopReason run();
    bool finished() const;
    StopReason stopReason() const;
    const Curve& curve() const;
    Curve takeCurve();
    void setCancelFlag(const std::atomic<bool>* flag);
    void requestCancel();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

using CurveProgressCallback = std::function<bool(const Curve& curve, std::size_t point_index)>;

Curve continueCurve(const CurveProblem& problem, const ContinuationOptions& options,
                    Direction direction = Direction::Forward,
                    const CurveProgressCallback& progress = {});
/// Both directions joined at the start (as continueBothDirections).
Curve continueCurveBothDirections(const CurveProblem& problem, const ContinuationOptions& options,
                                  const CurveProgressCallback& progress = {});

}  // namespace spinscape::core::continuation
