#pragma once
// The step loop of limit-cycle continuation, one converged orbit per step(), with progress
// and cancel as for equilibria (continuation::ContinuationIterator): predict along the
// tangent in (orbit, T, lambda), correct by Newton on the collocation system with the
// integral phase condition and the pseudo-arclength row, compute the Floquet multipliers,
// detect and locate LPC/PD/NS, adapt the step and the mesh, record.

#include <atomic>
#include <cstddef>
#include <memory>

#include "spinscape/core/cycles/CycleFamily.h"
#include "spinscape/core/cycles/CycleOptions.h"
#include "spinscape/core/cycles/CycleProblem.h"

namespace spinscape::core::cycles {

struct CycleStepOutcome {
    bool has_orbit = false;                        ///< an orbit was appended to family().orbits
    CycleStopReason stop = CycleStopReason::None;  ///< set when finished
    std::size_t orbit_index = 0;
    std::size_t new_special_points = 0;
};

class CycleIterator {
  public:
    /// Validates problem, options and start (InputError on bad input).
    CycleIterator(CycleProblem problem, CycleOptions options, CycleStart start);
    ~CycleIterator();
    CycleIterator(CycleIterator&&) noexcept;
    CycleIterator& operator=(CycleIterator&&) noexcept;

    /// Advances by one orbit or stops. Never throws for numerical trouble.
    CycleStepOutcome step();
    CycleStopReason run();
    bool finished() const;
    CycleStopReason stopReason() const;
    const CycleFamily& family() const;
    CycleFamily takeFamily();

    void setCancelFlag(const std::atomic<bool>* flag);
    void requestCancel();

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Convenience: runs a whole family.
CycleFamily continueCycles(const CycleProblem& problem, const CycleOptions& options,
                           const CycleStart& start);

}  // namespace spinscape::core::cycles
