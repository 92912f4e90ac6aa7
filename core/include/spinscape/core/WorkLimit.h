#pragma once
// Bounded work: every run estimates what it will do (integrator steps, history rows, basin
// cells, files, pixels, starts) from its inputs and is refused before it starts when an
// estimate is above its limit, with a message naming the inputs and the limit. The user
// lifts the limits explicitly (--allow-large). Values: docs/simulation.md "Limits".

#include <string>

namespace spinscape::core {

/// One bounded quantity: what is counted and the largest amount allowed.
struct WorkLimit {
    const char* what;
    double limit;
};

/// Integrator steps of one simulation (RK4 duration/dt): ~10 s of F-111A body12.
inline constexpr WorkLimit kSimulationSteps{"integrator steps", 1e7};
/// Samples of one time history (duration/output interval): ~300 MB at 40 columns.
inline constexpr WorkLimit kHistoryRows{"history rows", 1e6};
/// Cells of one basin grid.
inline constexpr WorkLimit kBasinCells{"basin cells", 1e6};
/// Integrator steps of a whole basin (cells x duration/dt): ~2 min of ALFLEX on 2 cores.
inline constexpr WorkLimit kBasinSteps{"integrator steps in all cells", 1e9};
/// Chunk job files of one --write-job.
inline constexpr WorkLimit kChunkFiles{"chunk files", 1024};
/// Multi-start Newton solves.
inline constexpr WorkLimit kMultiStarts{"starts", 1e5};
/// Pixels of one rendered image (4096 x 4096, 64 MB RGBA).
inline constexpr WorkLimit kImagePixels{"pixels", 4096.0 * 4096.0};
/// Nodes of a parameter grid (catastrophe map).
inline constexpr WorkLimit kGridNodes{"grid nodes", 250000};
/// Continuation points per direction.
inline constexpr WorkLimit kContinuationPoints{"points per direction", 1e6};

/// Throws InputError "<inputs>: <amount> <what> exceed the limit of <limit> (...)" when
/// amount (NaN counts as unbounded) is above the limit and allow_large is false.
void checkWork(double amount, const WorkLimit& limit, const std::string& inputs, bool allow_large);

/// A count for messages: "1.2e+310", "424013".
std::string formatCount(double amount);

}  // namespace spinscape::core
