// Xsens / Movella MT Manager text exports (one file per sensor) into the raw recording of
// docs/formats.md, so that recordings made with commercial sensors can be analysed.
//
// The export's layout: header lines starting with `//` (among them `// Update Rate: 100.0Hz`), then
// one comma-separated column line (e.g. `PacketCounter,SampleTimeFine,Acc_X,Acc_Y,Acc_Z,Gyr_X,
// Gyr_Y,Gyr_Z,Mag_X,Mag_Y,Mag_Z,Quat_q0,Quat_q1,Quat_q2,Quat_q3`), then one row per packet.
// Units: Acc_* m/s^2, Gyr_* rad/s, Mag_* in units of the local field (about 1 in an undisturbed
// field). Columns the importer does not need (the quaternion, which is Xsens's own estimate,
// SampleTimeFine, ...) are ignored.
//
// - Time: PacketCounter (a 16-bit counter that wraps at 65536) gives each row's time,
//   (unwrapped counter - the smallest first counter of all files) / rate. Files recorded together
//   (an MT Manager recording of several sensors) share the counter, so their rows line up. A jump
//   of more than one is a dropout: the missing packets are left out (no samples are invented).
//   A counter that does not advance (a repeated packet) is refused with its line.
// - The magnetometer is scaled to microtesla by a local field magnitude, by default 50 uT (the
//   order of the earth's field at mid latitudes; the IGRF value of the recording site is better).
//   Only the magnetometer's direction matters to the orientation filters, and the magnitude check
//   of the disturbance detection compares against the field seen at rest, so the default is safe
//   where the site's value is unknown.
// - Empty fields: an empty magnetometer field holds the sensor's previous reading (MT Manager
//   leaves it empty when the magnetometer ran slower than the inertial sensors); a row whose
//   accelerometer or gyroscope fields are empty is a dropout and is skipped. A file without
//   magnetometer columns is imported with a zero field and is for six-axis processing
//   (`angles --no-mag`).
#pragma once

#include "rehab/motion/body_model.h"
#include "rehab/motion/imu_sample.h"
#include "rehab/motion/raw_recording.h"
#include "rehab/motion/result.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace rehab::motion {

inline constexpr double kDefaultLocalFieldMicroT = 50.0;

struct XsensExport {
    /// From `// Update Rate: <R>Hz`, 0 when the header does not say.
    double updateRateHz = 0.0;
    /// Unwrapped packet counters, one per row kept.
    std::vector<long long> packetCounters;
    /// The samples with timeS still 0 (set when the files are combined); mag in units of the
    /// local field.
    std::vector<ImuSample> samples;
    bool hasMagnetometer = false;
    std::size_t droppedPackets = 0; ///< counter gaps
    std::size_t skippedRows = 0;    ///< rows with empty inertial fields
};

/// Reads one sensor's export; `name` (the file's path) starts every message, with the line.
Result<XsensExport> readXsensExport(std::istream& in, const std::string& name);
Result<XsensExport> readXsensExportFile(const std::string& path);

struct XsensSensor {
    Segment segment = Segment::Pelvis;
    XsensExport data;
};

struct XsensImportParams {
    /// Overrides the files' update rate when positive; needed when they do not state one.
    double sampleRateHz = 0.0;
    double localFieldMicroT = kDefaultLocalFieldMicroT;
    /// Calibration phases to mark in the recording's header (times from the start, seconds).
    std::vector<RawPhase> phases;
};

/// One raw recording from the sensors' exports: node ids 1.. in the given order, each on its
/// segment, the rows merged in time order. Refuses two sensors on one segment, differing update
/// rates, and phases outside the recording.
Result<RawRecording> combineXsensExports(const std::vector<XsensSensor>& sensors,
                                         const XsensImportParams& params = {});

} // namespace rehab::motion
