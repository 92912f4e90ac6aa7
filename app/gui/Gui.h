#pragma once
// Entry to the Qt workstation (app/gui). Kept behind one function so main.cpp and the
// headless commands do not depend on Qt headers.

#include <string>
#include <vector>

namespace spinscape::app {

/// Runs the Qt application. args: what followed `spinscape [gui]`, e.g. a session file.
int runGui(int argc, char** argv, const std::vector<std::string>& args);

}  // namespace spinscape::app
