#pragma once
// The files `spinscape run` writes for one computation of a study (what the workstation's
// panels compute, core::study): the formats the matching command writes, by the same
// writers, so a study's computation and a command line give files that read alike:
//   continuation  cN-branches.csv, cN-special.json        (as `continue --output/--special`)
//   curve         cN-curve.csv, cN-curve.json             (as `curve --output/--special`)
//   simulation    cN-history.csv, cN-events.json          (as `simulate --output/--events`)
//   trim          cN-trim.json                            (as `trim --output`)
//   basin         cN-basins.csv, cN-basins.json           (as `basin --output/--json`)
//   surface       cN-surface.json, cN-surface.csv [, cN-counts.csv]   (as `map`)
//   map           cN-map.json, cN-counts.csv [, cN-surface.csv]       (as `map --counts`)
//   cycles        cN-cycles.csv, cN-cycles.json           (as `cycles --output/--special`)
// N is the computation's id. Each JSON file's "run" record says which computation of which
// study made it ("command": "run", "args": ["--only", "cN"], "computation": {id, label,
// name, kind, provenance}) instead of a command line, since no command line made it.

#include <filesystem>
#include <string>
#include <vector>

#include "spinscape/core/study/Computation.h"
#include "spinscape/core/study/Result.h"

namespace spinscape::app {

/// "c3": how `spinscape run` names computation 3 (in its output and for --only).
std::string computationLabel(int id);

/// Writes the files of the result (whatever it holds: a failed trim still writes its JSON,
/// a result with nothing in it writes nothing) into output_dir; returns the files written.
/// The files depend on the computation and its result only (the record's compute_seconds
/// is the result's own), so a restored result writes the bytes its computation wrote.
/// Throws InputError when a file cannot be written.
std::vector<std::filesystem::path> writeComputationOutputs(
    const core::study::Computation& computation, const core::study::Result& result,
    const std::filesystem::path& output_dir);

}  // namespace spinscape::app
