#pragma once
// The step loop of one-parameter continuation, one converged point per step(), so a GUI
// worker or a CLI can show progress and cancel between points.
//
// Each step: predict along the tangent, correct (Newton on the bordered system), compute
// stability, adapt the step, detect and locate events, record (BifurcationKit's loop).

#include <atomic>
#include <cstddef>
#include <memory>

#include "spinscape/core/continuation/Branch.h"
#include "spinscape/core/continuation/ContinuationOptions.h"
#include "spinscape/core/continuation/ContinuationProblem.h"

namespace spinscape::core::continuation {

/// Forward: the free parameter increases at the start; Backward: it decreases. At a start
/// on a fold, Forward follows the largest tangent component's positive sense.
enum class Direction { Forward = 1, Backward = -1 };

/// Result of one step().
struct StepOutcome {
    bool has_point = false;             ///< a new point was appended to branch().points
    StopReason stop = StopReason::None; ///< set when the iterator has finished
    std::size_t point_index = 0;        ///< index of the new point
    std::size_t new_special_points = 0; ///< how many special points this step added
};

class ContinuationIterator {
public:
    /// Validates problem and options (InputError on bad input). The first step() corrects the
    /// start point at fixed lambda and returns it as point 0 (or NotConverging).
    ContinuationIterator(ContinuationProblem problem, ContinuationOptions options,
                         Direction direction = Direction::Forward);
    /// Start from a point with a given initial tangent (dx, dlambda) of size n + 1, e.g. for
    /// branch switching. The start point is recorded as point 0 as given (it should be a
    /// located point such as a BP, where Newton cannot be used); the next point is corrected on
    /// the hyperplane orthogonal to the tangent at distance options.ds. No events are detected
    /// on that first segment.
    ContinuationIterator(ContinuationProblem problem, ContinuationOptions options,
                         const Vector& initial_tangent);
    ~ContinuationIterator();
    ContinuationIterator(ContinuationIterator&&) noexcept;
    ContinuationIterator& operator=(ContinuationIterator&&) noexcept;

    /// Advances by one converged point or stops. Never throws for numerical trouble.
    StepOutcome step();
    /// Runs step() until finished; returns the stop reason.
    StopReason run();
    bool finished() const;
    StopReason stopReason() const;

    /// Points and special points so far (arclength increases along this direction).
    const Branch& branch() const;
    Branch takeBranch();

    /// A flag another thread may set; checked before each step and inside event location.
    void setCancelFlag(const std::atomic<bool>* flag);
    /// Thread-safe: makes the next step() return Cancelled.
    void requestCancel();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace spinscape::core::continuation
