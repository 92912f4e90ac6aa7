// spinscape: the one command users type. This program holds only the numeric commands
// (app/cli: models, describe, trim, continue, ...), linked against core alone, so it loads
// no Qt, VTK or GL library and a scripted study pays milliseconds per process. Everything
// else - the workstation (no command, `gui`), `render`, `run` - lives in spinscape-studio,
// which this program execs with the same arguments (docs/architecture.md, "One command,
// two programs").
//   spinscape                 the workstation on the built-in example session
//   spinscape <command> ...   a command (spinscape --help lists them all)

#include <iostream>
#include <string>
#include <vector>

#include "cli/Command.h"
#include "launcher/CommandLine.h"
#include "launcher/MpiLauncher.h"
#include "launcher/StudioLauncher.h"

int main(int argc, char** argv) {
    using namespace spinscape::app;
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (isTopLevelHelp(args)) {
        // The studio holds every command, so its list is the complete one.
        execStudio(argv);
        printUsage(std::cout);
        std::cout << "(only the numeric commands above are available: " << studioPath().string()
                  << " is missing)\n";
        return 0;
    }
    if (args.empty() || !CommandRegistry::instance().find(args[0])) return execStudio(argv);
    if (launchedByMpi()) return execMpiProgram(argv);
    return runCommand(args);
}
