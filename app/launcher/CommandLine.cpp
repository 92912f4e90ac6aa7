#include "launcher/CommandLine.h"

#include <algorithm>
#include <exception>
#include <iostream>
#include <new>

#include "cli/Command.h"
#include "spinscape/core/Error.h"

namespace spinscape::app {

namespace {

// An error is one line of readable length, whatever text (a 1 MB expression, a newline in
// a file name) it quotes.
std::string oneLine(const std::string& message) {
    std::string out = message.substr(0, std::min<std::size_t>(message.size(), 1000));
    for (char& c : out)
        if (c == '\n' || c == '\r') c = ' ';
    if (message.size() > 1000) out += "... (message cut)";
    return out;
}

}  // namespace

bool isTopLevelHelp(const std::vector<std::string>& args) {
    return !args.empty() && (args[0] == "--help" || args[0] == "-h" || args[0] == "help");
}

void printUsage(std::ostream& out) {
    out << "Usage: spinscape [<command> [options]]\n\n"
           "With no command, opens the workstation on the built-in example session;\n"
           "with no display, runs that session headless and writes its figures and data.\n\n"
           "Commands:\n";
    for (const auto& c : CommandRegistry::instance().all()) {
        std::string name = c.name;
        name.resize(12, ' ');
        out << "  " << name << c.summary << "\n";
    }
    out << "\n`spinscape <command> --help` describes each command.\n";
}

int runCommand(const std::vector<std::string>& args) {
    const auto* command = args.empty() ? nullptr : CommandRegistry::instance().find(args[0]);
    if (!command) {
        std::cerr << "spinscape: unknown command '" << (args.empty() ? "" : args[0])
                  << "' (spinscape --help lists them)\n";
        return 2;
    }
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (!rest.empty() && (rest[0] == "--help" || rest[0] == "-h")) {
        std::cout << command->help;
        return 0;
    }
    try {
        return command->run(rest);
    } catch (const core::InputError& e) {
        std::cerr << "spinscape " << command->name << ": " << oneLine(e.what()) << "\n";
        return 2;
    } catch (const std::bad_alloc&) {
        std::cerr << "spinscape " << command->name << ": out of memory (the work limits were lifted "
                  << "with --allow-large?)\n";
        return 3;
    } catch (const std::exception& e) {
        std::cerr << "spinscape " << command->name << ": internal error: " << oneLine(e.what()) << "\n";
        return 3;
    }
}

}  // namespace spinscape::app
