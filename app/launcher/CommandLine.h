#pragma once
// What both programs behind the `spinscape` command share: the top-level help and running
// one registered command with the house's exit statuses (0, 2 for bad input, 3 internal).

#include <iosfwd>
#include <string>
#include <vector>

namespace spinscape::app {

/// `spinscape --help`, `-h` or `help` as the first word.
bool isTopLevelHelp(const std::vector<std::string>& args);

/// The usage text with one line per command registered in this program.
void printUsage(std::ostream& out);

/// Runs args[0] with the words after it; `<command> --help` prints its help. Bad input is
/// reported as one line on stderr and exits 2, an unknown command too.
int runCommand(const std::vector<std::string>& args);

}  // namespace spinscape::app
