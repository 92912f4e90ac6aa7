#pragma once
// The result process's book of a grid run: the checkpoint (resumed chunks accepted up front,
// finished ones recorded as they come), the chunks still to compute, and the progress line.

#include <memory>
#include <vector>

#include "cli/grid/GridProgress.h"
#include "cli/grid/GridRun.h"
#include "spinscape/core/io/ChunkCheckpoint.h"

namespace spinscape::app {

class GridLedger {
public:
    GridLedger(const GridTask& task, const GridRunOptions& options);
    /// Chunks not in the checkpoint, in order.
    const std::vector<int>& todo() const { return todo_; }
    /// Accepts a computed chunk, records it in the checkpoint, advances the progress.
    void finish(int chunk, const std::vector<double>& data);

private:
    const GridTask& task_;
    std::unique_ptr<core::ChunkCheckpoint> checkpoint_;
    std::vector<int> todo_;
    GridProgress progress_;
};

}  // namespace spinscape::app
