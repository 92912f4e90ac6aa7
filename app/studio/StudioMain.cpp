// spinscape-studio: the half of the `spinscape` command that links Qt 6, VTK and OSMesa -
// the workstation (`gui`, the default) and the commands that draw (`render`, `run`), plus
// every numeric command, since a session's runs execute in this process. Users do not call
// it directly: bin/spinscape execs it with its own argv (app/main.cpp).

#include <iostream>
#include <string>
#include <vector>

#include "launcher/CommandLine.h"
#include "studio/GuiCommand.h"

int main(int argc, char** argv) {
    using namespace spinscape::app;
    std::vector<std::string> args(argv + 1, argv + argc);
    if (isTopLevelHelp(args)) {
        printUsage(std::cout);
        return 0;
    }
    keepQtArguments(argc, argv);
    if (args.empty()) args = {"gui"};
    return runCommand(args);
}
