// The table of rehabmotion-cli's commands. Add a command by writing app/commands/<name>_command.cpp
// with a function of type CommandFunction, declaring it below, adding one line to the table, and
// listing the file in app/CMakeLists.txt (REHAB_CLI_SOURCES).
#include "commands/commands.h"

#include <vector>

namespace rehab::cli {

// Command functions, one declaration per command, in table order.

std::span<const Command> commands() {
    // {name, one-line summary for the help, function}
    static const std::vector<Command> table = {};
    return table;
}

} // namespace rehab::cli
