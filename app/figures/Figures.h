#pragma once
// The figure types of a session (docs/figures.md). Each draws from its runs' output files
// in output_dir and returns the files it wrote; bad fields are InputErrors naming the figure.

#include <filesystem>
#include <vector>

#include "spinscape/core/session/Session.h"

namespace spinscape::app::figures {

using Files = std::vector<std::filesystem::path>;
Files drawBranchPlot(const core::Session&, const core::SessionFigure&, const std::filesystem::path&);
Files drawTimePlot(const core::Session&, const core::SessionFigure&, const std::filesystem::path&);
Files drawAircraft(const core::Session&, const core::SessionFigure&, const std::filesystem::path&);
Files drawAttitudeFrames(const core::Session&, const core::SessionFigure&, const std::filesystem::path&);
Files drawSurface(const core::Session&, const core::SessionFigure&, const std::filesystem::path&);

/// Dispatches on figure.type; InputError for an unknown type listing the known ones.
Files drawFigure(const core::Session&, const core::SessionFigure&, const std::filesystem::path&);

}  // namespace spinscape::app::figures
