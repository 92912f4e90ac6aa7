#pragma once
// Where Spinscape's data (models, sessions, scenarios, meshes) live.

#include <filesystem>

namespace spinscape::core {

/// The resources folder: $SPINSCAPE_RESOURCE_DIR when set and not empty, else the source
/// tree's resources/ this build was configured from. Kept out of every compile line (one
/// translation unit holds the path) so build folders of different checkouts share ccache.
std::filesystem::path resourceDir();

}  // namespace spinscape::core
