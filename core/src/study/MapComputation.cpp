#include "MapComputation.h"

#include <atomic>
#include <chrono>

#include "spinscape/core/analysis/CatastropheMap.h"
#include "spinscape/core/analysis/SurfaceBuilder.h"

namespace spinscape::core::study {

namespace {

bool cancelRequested(const RunControl& control) {
    return control.cancel && control.cancel->load(std::memory_order_relaxed);
}

}  // namespace

void runMapComputation(const Computation& c, const RunControl& control, Result& result) {
    const MapSpec& spec = c.map;
    analysis::CatastropheMap map;
    map.system_name = c.system->name();
    map.grid = analysis::emptyCountGrid(spec.counts);
    const int rows = spec.counts.steps2;
    const auto surface_rows = spec.curves ? static_cast<int>(spec.surface.parameter2_values.size()) : 0;
    const double total = rows + surface_rows;
    // At most every partial_interval_s: a fine grid's rows come faster than a window can
    // redraw a map, and a flood of partials would hold back the final result.
    auto last = std::chrono::steady_clock::now();
    auto send = [&](double done) {
        const auto now = std::chrono::steady_clock::now();
        if (!control.on_partial || std::chrono::duration<double>(now - last).count() < control.partial_interval_s) return;
        last = now;
        Result partial;
        partial.status = ResultStatus::Running;
        partial.progress = done / total;
        partial.map = map;
        control.on_partial(partial);
    };
    for (int j = 0; j < rows; ++j) {
        if (cancelRequested(control)) {
            result.status = ResultStatus::Cancelled;
            break;
        }
        map.grid.newton_solves += analysis::countEquilibriaRow(*c.system, spec.counts, j, map.grid);
        send(j + 1);
    }
    if (result.status != ResultStatus::Cancelled && spec.curves) {
        auto progress = [&](std::size_t done, std::size_t) {
            send(rows + static_cast<double>(done));
            return !cancelRequested(control);
        };
        result.surface = analysis::buildEquilibriumSurface(c.system, spec.surface, progress);
        if (cancelRequested(control)) result.status = ResultStatus::Cancelled;
        map.curves = result.surface->fold_curves;
    }
    result.progress = 1.0;
    result.map = analysis::makeCatastropheMap(std::move(map.system_name), std::move(map.grid), std::move(map.curves));
}

}  // namespace spinscape::core::study
