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
int patientCommand(const QStringList& arguments, QTextStream& out, QTextStream& err);
int sessionsCommand(const QStringList& arguments, QTextStream& out, QTextStream& err);
int reportCommand(const QStringList& arguments, QTextStream& out, QTextStream& err);
int importCommand(const QStringList& arguments, QTextStream& out, QTextStream& err);
int exportCommand(const QStringList& arguments, QTextStream& out, QTextStream& err);
int importXsensCommand(const QStringList& arguments, QTextStream& out, QTextStream& err);
int auditCommand(const QStringList& arguments, QTextStream& out, QTextStream& err);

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
        // {..., true}: a session command, which takes the global --database option.
        {"patient", "Add a patient to the database (or list the patients).", patientCommand, true},
        {"sessions", "List a patient's sessions with their headline ranges.", sessionsCommand,
         true},
        {"report", "Write the PDF report of a session or of a before/after comparison.",
         reportCommand, true},
        {"import", "Import a raw recording CSV into a new session of a patient.", importCommand,
         true},
        {"import-xsens", "Convert Xsens MT Manager text exports into a raw recording CSV.",
         importXsensCommand},
        {"export", "Export a session as CSV, raw CSV, BVH, C3D or OpenSim (.sto/.mot).",
         exportCommand, true},
        {"audit", "Verify the audit log's hash chain, or list its entries.", auditCommand, true},
    };
    return table;
}

} // namespace rehab::cli
