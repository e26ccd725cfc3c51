// Reading a report's data from the database (see the header).
#include "rehab/session/report_data.h"

#include "rehab/motion/clinical_angles.h"
#include "rehab/motion/normative_ranges.h"
#include "rehab/motion/units.h"
#include "rehab/reporting/export_privacy.h"
#include "rehab/session/session_export.h"

#include <QCoreApplication>
#include <QImage>
#include <QRegularExpression>
#include <algorithm>
#include <cmath>
#include <map>

namespace rehab::session {
namespace {

QString trReportData(const char* text) {
    return QCoreApplication::translate("rehab::session::ReportData", text);
}

tl::unexpected<Error> failWith(const QString& message) {
    return fail(message.toStdString());
}

reporting::ReportCalibration calibrationOf(const storage::StoredCalibration& stored) {
    const motion::SensorCalibration& c = stored.calibration;
    reporting::ReportCalibration r;
    r.calibratedAtUtc = c.calibratedAtUnixMs > 0
                            ? QDateTime::fromMSecsSinceEpoch(c.calibratedAtUnixMs, Qt::UTC)
                            : stored.storedAtUtc;
    r.gyroEstimated = c.gyro.estimated;
    r.gyroBiasDegPerS = motion::radToDeg(c.gyro.biasRadPerS.norm());
    r.accFitted = c.acc.fitted;
    r.accResidualMPerS2 = c.acc.residualMPerS2;
    r.accPoseCount = c.acc.staticPoseCount;
    r.magFitted = c.mag.fitted;
    r.magResidualPercent = c.mag.residualPercent;
    r.magCoveragePercent = 100.0 * c.mag.coverageFraction;
    return r;
}

/// Blanks the patient's name, and each of its words, out of free text.
QString withoutName(QString text, const QString& name) {
    if (name.trimmed().isEmpty())
        return text;
    QStringList parts = name.split(QRegularExpression(QStringLiteral("\\s+")), Qt::SkipEmptyParts);
    parts.prepend(name.trimmed());
    for (const QString& part : parts) {
        if (part.size() >= 2)
            text.replace(part, QStringLiteral("***"), Qt::CaseInsensitive);
    }
    return text;
}

Result<reporting::ReportSession> sessionOf(storage::Database& database,
                                           const storage::SessionRecord& record,
                                           const ReportRequest& request,
                                           const QString& nameToHide) {
    reporting::ReportSession s;
    s.id = record.id;
    s.startedAtUtc = record.startedAtUtc;
    s.durationS = record.durationS;
    s.kindKey = storage::sessionKindKey(record.kind);
    s.statusKey = storage::sessionStatusKey(record.status);
    s.exercise = withoutName(record.exercise, nameToHide);
    s.clinician = record.clinician;
    s.sourceDescription = record.sourceDescription;
    s.simulated = record.simulated;
    s.sampleRateHz = record.sampleRateHz;
    s.notes = request.pseudonymise ? QString() : record.notes;

    for (const storage::SessionNode& node : record.nodes) {
        reporting::ReportNode n;
        n.nodeId = node.nodeId;
        n.nodeKey = node.nodeKey;
        n.segment = node.segment;
        n.postureCalibrated = node.qSegmentFromSensor.has_value();
        if (node.calibrationId) {
            const Result<storage::StoredCalibration> stored =
                database.calibrations().get(*node.calibrationId);
            if (stored)
                n.calibration = calibrationOf(*stored);
        }
        s.nodes.push_back(std::move(n));
    }

    for (const storage::AngleSummary& summary : record.summaries) {
        if (summary.measured())
            s.angles.push_back(summary);
    }
    // Channel table order for known channels, then the others by name.
    std::stable_sort(s.angles.begin(), s.angles.end(), [](const auto& a, const auto& b) {
        const std::size_t oa = a.channel ? motion::index(*a.channel) : motion::kAngleChannelCount;
        const std::size_t ob = b.channel ? motion::index(*b.channel) : motion::kAngleChannelCount;
        return oa != ob ? oa < ob : storage::channelNameOf(a) < storage::channelNameOf(b);
    });

    const Result<std::vector<storage::Marker>> markers = database.recordings().markers(record.id);
    if (!markers)
        return tl::unexpected(markers.error());
    for (const storage::Marker& m : *markers) {
        if (!isHeaderLineMarker(m.label)) // an imported file's header line, not a marker
            s.markers.push_back({m.timeS, withoutName(m.label, nameToHide)});
    }
    return s;
}

const motion::AngleSummary* findAngle(const reporting::ReportSession& s, const QString& channel) {
    const auto it = std::find_if(s.angles.begin(), s.angles.end(), [&](const auto& a) {
        return storage::channelNameOf(a) == channel;
    });
    return it == s.angles.end() ? nullptr : &*it;
}

/// The channels with the largest ranges in the session, largest first.
std::vector<QString> largestRanges(const reporting::ReportSession& s, int count) {
    std::vector<motion::AngleSummary> angles = s.angles;
    std::stable_sort(angles.begin(), angles.end(),
                     [](const auto& a, const auto& b) { return a.rangeDeg() > b.rangeDeg(); });
    std::vector<QString> channels;
    for (const motion::AngleSummary& a : angles) {
        if (static_cast<int>(channels.size()) >= count)
            break;
        channels.push_back(storage::channelNameOf(a));
    }
    return channels;
}

/// The curves of `channels` over the whole session, or with `steps` (comparing by protocol
/// step) each over the first step of its movement, time from the step's start; a movement whose
/// step was not performed has no curve.
Result<void> addCurves(storage::Database& database, reporting::ReportSession& s,
                       const std::vector<QString>& channels, int points,
                       const std::vector<storage::ProtocolStepRange>* steps) {
    for (const QString& channel : channels) {
        if (!findAngle(s, channel))
            continue;
        Result<storage::AngleSeries> series = storage::AngleSeries{};
        if (steps == nullptr) {
            series = database.recordings().angleSeries(s.id, channel);
        } else {
            const auto step = std::find_if(steps->begin(), steps->end(), [&](const auto& r) {
                return r.step.movement == channel;
            });
            if (step == steps->end() || !step->step.startS || !step->step.endS)
                continue;
            series = database.recordings().angleSeriesInWindow(s.id, channel, *step->step.startS,
                                                               *step->step.endS);
        }
        if (!series)
            return tl::unexpected(series.error());
        if (series->timeS.empty())
            continue;
        std::vector<double> degrees(series->valuesRad.size());
        std::transform(series->valuesRad.begin(), series->valuesRad.end(), degrees.begin(),
                       [](double rad) { return motion::radToDeg(rad); });
        std::vector<double> times = series->timeS;
        const double t0 = times.front() < 0.0 ? times.front() : 0.0;
        for (double& t : times)
            t -= t0;
        s.curves.push_back(thinCurve(channel, times, degrees, points));
    }
    return {};
}

} // namespace

reporting::ReportCurve thinCurve(const QString& channel, const std::vector<double>& timeS,
                                 const std::vector<double>& valuesDeg, int points) {
    reporting::ReportCurve curve;
    curve.channel = channel;
    const std::size_t n = std::min(timeS.size(), valuesDeg.size());
    const std::size_t bins = static_cast<std::size_t>(std::max(1, points / 2));
    if (n <= 2 * bins) {
        curve.timeS.assign(timeS.begin(), timeS.begin() + static_cast<std::ptrdiff_t>(n));
        curve.valuesDeg.assign(valuesDeg.begin(),
                               valuesDeg.begin() + static_cast<std::ptrdiff_t>(n));
        return curve;
    }
    curve.timeS.reserve(2 * bins);
    curve.valuesDeg.reserve(2 * bins);
    for (std::size_t b = 0; b < bins; ++b) {
        const std::size_t from = b * n / bins;
        const std::size_t to = (b + 1) * n / bins;
        std::size_t lo = from;
        std::size_t hi = from;
        for (std::size_t i = from; i < to; ++i) {
            if (!std::isfinite(valuesDeg[i]))
                continue;
            if (!std::isfinite(valuesDeg[lo]) || valuesDeg[i] < valuesDeg[lo])
                lo = i;
            if (!std::isfinite(valuesDeg[hi]) || valuesDeg[i] > valuesDeg[hi])
                hi = i;
        }
        for (std::size_t i : {std::min(lo, hi), std::max(lo, hi)}) {
            if (std::isfinite(valuesDeg[i])) {
                curve.timeS.push_back(timeS[i]);
                curve.valuesDeg.push_back(valuesDeg[i]);
            }
        }
    }
    return curve;
}

namespace {

/// A pseudonymised report (docs/reliability.md, "Exports that leave the clinic"): a random
/// pseudonym of this report instead of the clinic id, the sessions numbered 1 and 2 within the
/// report instead of the database's ids, and no free text (exercise, clinician, source
/// description with its file name, notes, marker labels). The document prints dates as the year
/// only (ReportContent::pseudonymised).
void pseudonymiseReportContent(reporting::ReportContent& content) {
    content.patient.clinicId = reporting::randomExportPseudonym();
    const auto strip = [](reporting::ReportSession& s, std::int64_t number) {
        s.id = number;
        s.exercise.clear();
        s.clinician.clear();
        s.sourceDescription.clear();
        s.notes.clear();
        for (reporting::ReportMarker& marker : s.markers)
            marker.label = QStringLiteral("marker");
        for (reporting::ReportNode& node : s.nodes)
            node.nodeKey = QStringLiteral("node-%1").arg(node.nodeId);
    };
    strip(content.session, 1);
    if (content.after)
        strip(*content.after, 2);
    for (reporting::ReportTrend& trend : content.trends) {
        std::int64_t number = 0;
        for (reporting::ReportTrendPoint& point : trend.points)
            point.sessionId = ++number;
    }
}

} // namespace

Result<reporting::ReportContent> assembleReportContent(storage::Database& database,
                                                       const ReportRequest& request) {
    Result<storage::SessionRecord> first = database.sessions().get(request.sessionId);
    if (!first)
        return tl::unexpected(first.error());
    std::optional<storage::SessionRecord> second;
    if (request.compareSessionId) {
        if (*request.compareSessionId == request.sessionId) {
            return failWith(trReportData(QT_TRANSLATE_NOOP(
                                             "rehab::session::ReportData",
                                             "A comparison needs two different sessions; both are "
                                             "session %1."))
                                .arg(request.sessionId));
        }
        Result<storage::SessionRecord> other = database.sessions().get(*request.compareSessionId);
        if (!other)
            return tl::unexpected(other.error());
        if (other->patientId != first->patientId) {
            return failWith(
                trReportData(QT_TRANSLATE_NOOP("rehab::session::ReportData",
                                               "Sessions %1 and %2 belong to different patients; a "
                                               "comparison needs two sessions of one patient."))
                    .arg(request.sessionId)
                    .arg(*request.compareSessionId));
        }
        second = std::move(*other);
        if (second->startedAtUtc < first->startedAtUtc)
            std::swap(*first, *second);
    }

    const storage::ExportPrivacy privacy = request.pseudonymise
                                               ? storage::ExportPrivacy::Pseudonymised
                                               : storage::ExportPrivacy::Identified;
    const Result<storage::PatientExport> exported =
        database.queries().exportPatient(first->patientId, privacy);
    if (!exported)
        return tl::unexpected(exported.error());
    QString nameToHide;
    if (request.pseudonymise) {
        // Only to blank it out of free text; it is never copied into the report.
        const Result<storage::PatientRecord> full = database.patients().get(first->patientId);
        if (full)
            nameToHide = full->displayName;
    }

    reporting::ReportContent content;
    content.clinicName = request.clinicName;
    if (!request.clinicLogoPath.isEmpty())
        content.clinicLogo = QImage(request.clinicLogoPath);
    content.pseudonymised = request.pseudonymise;
    const storage::PatientRecord& p = exported->patient;
    content.patient.clinicId = p.clinicId;
    if (!request.pseudonymise) {
        content.patient.displayName = p.displayName;
        content.patient.dateOfBirth = p.dateOfBirth;
        content.patient.diagnosis = p.diagnosis;
    }
    content.patient.sexKey = storage::sexKey(p.sex);
    content.patient.heightM = p.heightM;
    content.patient.affectedSideKey = storage::affectedSideKey(p.affectedSide);

    Result<reporting::ReportSession> before = sessionOf(database, *first, request, nameToHide);
    if (!before)
        return tl::unexpected(before.error());
    content.session = std::move(*before);
    if (second) {
        Result<reporting::ReportSession> after = sessionOf(database, *second, request, nameToHide);
        if (!after)
            return tl::unexpected(after.error());
        content.after = std::move(*after);
    }

    // Two sessions recorded with a protocol compare movement by movement: each one's angles are
    // its steps' movements over their own steps (a step not reached has none).
    std::vector<storage::ProtocolStepRange> beforeSteps;
    std::vector<storage::ProtocolStepRange> afterSteps;
    if (content.after) {
        Result<std::vector<storage::ProtocolStepRange>> b =
            database.sessions().stepRanges(first->id);
        if (!b)
            return tl::unexpected(b.error());
        Result<std::vector<storage::ProtocolStepRange>> a =
            database.sessions().stepRanges(second->id);
        if (!a)
            return tl::unexpected(a.error());
        beforeSteps = *b;
        afterSteps = *a;
        if (!b->empty() && !a->empty()) {
            content.byProtocolStep = true;
            for (const auto& [session, steps] :
                 {std::pair{&content.session, &*b}, std::pair{&*content.after, &*a}}) {
                session->angles.clear();
                for (const storage::ProtocolStepRange& step : *steps) {
                    if (step.summary.measured() && !findAngle(*session, step.step.movement))
                        session->angles.push_back(step.summary);
                }
            }
        }
    }

    // The curves and trends of the angles the (latest) session moved most.
    const reporting::ReportSession& latest = content.after ? *content.after : content.session;
    std::vector<QString> channels = largestRanges(latest, request.curveCount);
    if (content.after) {
        for (const QString& c : largestRanges(content.session, request.curveCount)) {
            if (static_cast<int>(channels.size()) < request.curveCount &&
                std::find(channels.begin(), channels.end(), c) == channels.end())
                channels.push_back(c);
        }
    }
    const bool bySteps = content.byProtocolStep;
    if (Result<void> r = addCurves(database, content.session, channels, request.curvePoints,
                                   bySteps ? &beforeSteps : nullptr);
        !r)
        return tl::unexpected(r.error());
    if (content.after) {
        if (Result<void> r = addCurves(database, *content.after, channels, request.curvePoints,
                                       bySteps ? &afterSteps : nullptr);
            !r)
            return tl::unexpected(r.error());
    }

    std::vector<storage::SessionRecord> sessions = exported->sessions;
    std::stable_sort(sessions.begin(), sessions.end(),
                     [](const auto& a, const auto& b) { return a.startedAtUtc < b.startedAtUtc; });
    for (const QString& channel : channels) {
        reporting::ReportTrend trend;
        trend.channel = channel;
        for (const storage::SessionRecord& s : sessions) {
            for (const storage::AngleSummary& summary : s.summaries) {
                if (summary.measured() && storage::channelNameOf(summary) == channel)
                    trend.points.push_back({s.id, s.startedAtUtc, summary.rangeDeg()});
            }
        }
        content.trends.push_back(std::move(trend));
    }
    if (request.pseudonymise)
        pseudonymiseReportContent(content);
    return content;
}

} // namespace rehab::session
