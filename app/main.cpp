// spinscape: one program for the GUI workstation and the headless command line.
//   spinscape                 the workstation on the built-in example session
//                             (headless `run` of the same session when there is no display)
//   spinscape <command> ...   a headless command (spinscape --help lists them)

#include <algorithm>
#include <cstdlib>
#include <new>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli/Command.h"
#include "gui/Gui.h"
#include "spinscape/core/Error.h"

namespace {

void printUsage() {
    std::cout << "Usage: spinscape [<command> [options]]\n\n"
                 "With no command, opens the workstation on the built-in example session;\n"
                 "with no display, runs that session headless and writes its figures and data.\n\n"
                 "Commands:\n";
    for (const auto& c : spinscape::app::CommandRegistry::instance().all()) {
        std::string name = c.name;
        name.resize(12, ' ');
        std::cout << "  " << name << c.summary << "\n";
    }
    std::cout << "\n`spinscape <command> --help` describes each command.\n";
}

// An error is one line of readable length, whatever text (a 1 MB expression, a newline in
// a file name) it quotes.
std::string oneLine(const std::string& message) {
    std::string out = message.substr(0, std::min<std::size_t>(message.size(), 1000));
    for (char& c : out)
        if (c == '\n' || c == '\r') c = ' ';
    if (message.size() > 1000) out += "... (message cut)";
    return out;
}

bool hasDisplay() {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    return (display && *display) || (wayland && *wayland);
}

}  // namespace

int main(int argc, char** argv) {
    using spinscape::app::CommandRegistry;
    std::vector<std::string> args(argv + 1, argv + argc);
    if (!args.empty() && (args[0] == "--help" || args[0] == "-h" || args[0] == "help")) {
        printUsage();
        return 0;
    }
    if (args.empty() || args[0] == "gui") {
        if (!args.empty()) args.erase(args.begin());
        if (hasDisplay()) return spinscape::app::runGui(argc, argv, args);
        std::cerr << "spinscape: no display; running the example session headless\n";
        args = {"run", "--example"};
    }
    const auto* command = CommandRegistry::instance().find(args[0]);
    if (!command) {
        std::cerr << "spinscape: unknown command '" << args[0] << "' (spinscape --help lists them)\n";
        return 2;
    }
    std::vector<std::string> rest(args.begin() + 1, args.end());
    if (!rest.empty() && (rest[0] == "--help" || rest[0] == "-h")) {
        std::cout << command->help;
        return 0;
    }
    try {
        return command->run(rest);
    } catch (const spinscape::core::InputError& e) {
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
