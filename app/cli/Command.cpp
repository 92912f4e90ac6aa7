#include "cli/Command.h"

namespace spinscape::app {

CommandRegistry& CommandRegistry::instance() {
    static CommandRegistry registry;
    return registry;
}

void CommandRegistry::add(CommandSpec spec) { commands_.push_back(std::move(spec)); }

const CommandSpec* CommandRegistry::find(const std::string& name) const {
    for (const auto& c : commands_)
        if (c.name == name) return &c;
    return nullptr;
}

}  // namespace spinscape::app
