#include "SurfaceComputation.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "spinscape/core/analysis/CatastropheMap.h"
#include "spinscape/core/analysis/SurfaceRows.h"

namespace spinscape::core::study {

namespace an = analysis;

namespace {

bool cancelled(const RunControl& control) { return control.cancel && control.cancel->load(std::memory_order_relaxed); }

// Each thread takes the next row until none is left or the run is cancelled; the first
// exception stops the hand-out and is rethrown on the calling thread.
std::vector<std::optional<an::SurfaceRow>> computeRows(const Computation& c, const RunControl& control,
                                                       const std::vector<std::vector<Vector>>& starts) {
    const std::size_t rows = c.surface.parameter2_values.size();
    std::vector<std::optional<an::SurfaceRow>> out(rows);
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    auto work = [&] {
        for (;;) {
            const std::size_t r = next.fetch_add(1);
            if (r >= rows || cancelled(control)) return;
            try {
                out[r] = an::computeSurfaceRow(c.system, c.surface, r, starts[r]);
            } catch (...) {
                std::lock_guard lock(failure_mutex);
                if (!failure) failure = std::current_exception();
                next = rows;
                return;
            }
        }
    };
    const std::size_t threads =
        std::min<std::size_t>(rows, std::max(1u, std::thread::hardware_concurrency()));
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
    return out;
}

}  // namespace

void runSurfaceComputation(const Computation& c, const RunControl& control, Result& result) {
    c.surface.validate(*c.system);
    an::EquilibriumSurface s = an::emptySurface(*c.system, c.surface);
    const std::vector<std::vector<Vector>> starts = an::surfaceRowStarts(*c.system, c.surface);
    std::vector<std::optional<an::SurfaceRow>> rows = computeRows(c, control, starts);
    // The rows in order up to the first one not done (a cancelled run keeps those).
    std::size_t done = 0;
    while (done < rows.size() && rows[done]) {
        an::addSurfaceRow(s, static_cast<int>(done), std::move(*rows[done]));
        ++done;
    }
    s.parameter2_values.resize(done);
    an::completeSurface(c.system, c.surface, s);
    result.surface = std::move(s);
    if (done < c.surface.parameter2_values.size()) result.status = ResultStatus::Cancelled;
    if (!c.surface_counts || result.status == ResultStatus::Cancelled) return;
    // Row by row as the CLI's chunks do, so the counts equal `map --counts`; cancel between rows.
    an::CountGrid grid = an::emptyCountGrid(*c.surface_counts);
    for (int j = 0; j < c.surface_counts->steps2; ++j) {
        if (cancelled(control)) {
            result.status = ResultStatus::Cancelled;
            break;
        }
        grid.newton_solves += an::countEquilibriaRow(*c.system, *c.surface_counts, j, grid);
    }
    result.counts = std::move(grid);
}

}  // namespace spinscape::core::study
