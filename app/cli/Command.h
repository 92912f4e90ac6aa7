#pragma once
// The headless command line: each `spinscape <command>` is one CommandSpec, registered
// from its own file by a static RegisterCommand, so commands are added without a central list.

#include <functional>
#include <string>
#include <vector>

namespace spinscape::app {

struct CommandSpec {
    std::string name;     ///< "render", "trim", "continue", ...
    std::string summary;  ///< one line for `spinscape --help`
    std::string help;     ///< full text for `spinscape <name> --help`
    /// Runs with the arguments after the command name. Throws core::InputError for bad
    /// input (reported as one line on stderr, exit 2); returns the exit status otherwise.
    std::function<int(const std::vector<std::string>& args)> run;
};

class CommandRegistry {
public:
    static CommandRegistry& instance();
    void add(CommandSpec spec);
    const CommandSpec* find(const std::string& name) const;
    const std::vector<CommandSpec>& all() const { return commands_; }

private:
    std::vector<CommandSpec> commands_;
};

struct RegisterCommand {
    explicit RegisterCommand(CommandSpec spec) { CommandRegistry::instance().add(std::move(spec)); }
};

}  // namespace spinscape::app
