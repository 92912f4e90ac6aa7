#pragma once
// `spinscape gui` as a registered command, so it has --help and a line in `spinscape --help`
// like every other command. QApplication wants the process's own argc/argv: main hands them
// over before dispatching.

namespace spinscape::app {

void keepQtArguments(int argc, char** argv);

}  // namespace spinscape::app
