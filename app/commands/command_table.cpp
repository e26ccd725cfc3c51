// The table of rehabmotion-cli's commands. Add a command by writing app/commands/<name>_command.cpp
// with a function of type CommandFunction, declaring it below, adding one line to the table, and
// listing the file in app/CMakeLists.txt (REHAB_CLI_SOURCES).
#include "commands/commands.h"

#include <vector>

namespace rehab::cli {

// Command functions, one declaration per command, in table order.
int anglesCommand(const QStringList& arguments, QTextStream& out, QTextStream& err);
int simulateCommand(const QStringList& arguments, QTextStream& out, QTextStream& err);
int calibrateMagCommand(const QStringList& arguments, QTextStream& out, QTextStream& err);
int calibrationReportCommand(const QStringList& arguments, QTextStream& out, QTextStream& err);
int orientationCommand(const QStringList& arguments, QTextStream& out, QTextStream& err);
int evalBroadCommand(const QStringList& arguments, QTextStream& out, QTextStream& err);

std::span<const Command> commands() {
    // {name, one-line summary for the help, function}
    static const std::vector<Command> table = {
        {"angles", "Compute the clinical joint angles of a raw recording.", anglesCommand},
        {"simulate", "Write a simulated raw recording of an exercise, with its true angles.",
         simulateCommand},
        {"calibrate-mag", "Fit each node's magnetometer hard and soft iron from a raw recording.",
         calibrateMagCommand},
        {"calibration-report", "Measure the sensor calibration on the BROAD trials of a folder.",
         calibrationReportCommand},
        {"orientation", "Estimate the orientation of every row of a BROAD-format trial.",
         orientationCommand},
        {"eval-broad", "Score an orientation filter on the BROAD trials of a folder.",
         evalBroadCommand},
    };
    return table;
}

} // namespace rehab::cli
