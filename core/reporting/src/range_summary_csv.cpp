// The CSV export of a session's range-of-motion summary (format version 1, degrees).
#include "rehab/reporting/range_summary_csv.h"

#include "rehab/motion/body_model.h"
#include "rehab/motion/joint_angles.h"
#include "rehab/motion/units.h"
#include "rehab/reporting/export_privacy.h"

#include <QFileInfo>
#include <QSaveFile>
#include <QStringList>

using namespace Qt::StringLiterals;

namespace rehab::reporting {

namespace {

// A line break inside a header value would start a line the reader takes for data.
QString singleLine(const QString& text) {
    QString line = text;
    line.replace(u'\r', u' ');
    line.replace(u'\n', u' ');
    return line;
}

QString degreesText(double rad) {
    QString text = QString::number(motion::radToDeg(rad), 'f', 3);
    // A value that rounds to zero from below is zero to a reader, not "-0.000".
    if (text == u"-0.000"_s)
        text = u"0.000"_s;
    return text;
}

QString percentText(double share) {
    QString text = QString::number(share * 100.0, 'f', 1);
    if (text == u"-0.0"_s)
        text = u"0.0"_s;
    return text;
}

QString rowOf(const motion::AngleSummary& range) {
    const motion::AngleChannelInfo& channel = motion::angleChannelInfo(*range.channel);
    const bool measured = range.measured();
    const QStringList fields = {
        QString::fromUtf8(channel.name.data(), static_cast<qsizetype>(channel.name.size())),
        measured ? degreesText(range.minRad) : QString(),
        measured ? degreesText(range.maxRad) : QString(),
        measured ? degreesText(range.rangeRad()) : QString(),
        degreesText(channel.limitMinRad),
        degreesText(channel.limitMaxRad),
        // A measured angle without a published normal arc has been written "nan" since version 1.
        measured ? percentText(range.shareOfNormalRange().value_or(motion::kNaN)) : QString(),
        QString::number(range.sampleCount),
        QString::number(range.outOfRangeCount),
    };
    return fields.join(u',');
}

} // namespace

Result<void> writeRangeSummaryCsv(const QString& filePath, const SummaryHeader& header,
                                  std::span<const motion::AngleSummary> ranges) {
    for (const motion::AngleSummary& range : ranges) {
        if (!range.channel || motion::index(*range.channel) >= motion::kAngleChannelCount) {
            return fail(ErrorCode::InvalidInput,
                        REHAB_TR_NOOP("rehab::reporting", "Could not write %1: the summary "
                                                          "contains an unknown angle channel."),
                        filePath);
        }
    }
    // QSaveFile would only notice at commit time, after writing a temporary file beside it.
    if (QFileInfo(filePath).isDir())
        return fail(
            ErrorCode::InvalidInput,
            REHAB_TR_NOOP("rehab::reporting::ReportText", "Could not write %1: it is a folder."),
            filePath);

    QString text;
    text += u"# rehabmotion-summary 1\n"_s;
    text += u"# patient %1\n"_s.arg(singleLine(header.patientLabel));
    text += u"# session_start_utc %1\n"_s.arg(
        header.sessionStartUtc.toUTC().toString(Qt::ISODateWithMs));
    text += u"# exercise %1\n"_s.arg(singleLine(header.exercise));
    text += header.simulated ? u"# data simulated\n"_s : u"# data measured\n"_s;
    text += u"angle,min_deg,max_deg,range_deg,normal_min_deg,normal_max_deg,share_of_normal_pct,"
            u"samples,out_of_range_samples\n"_s;
    for (const motion::AngleSummary& range : ranges)
        text += rowOf(range) + u'\n';

    // QSaveFile writes to a temporary file and renames it over the target on commit, so a reader
    // never sees half a file and a failure leaves any earlier export intact.
    QSaveFile file(filePath);
    if (!file.open(QIODevice::WriteOnly) || !restrictToOwner(file)) {
        const QString reason = file.errorString();
        file.cancelWriting();
        return fail(ErrorCode::Io,
                    REHAB_TR_NOOP("rehab::reporting::ReportText", "Could not write %1: %2"),
                    filePath, reason);
    }
    const QByteArray bytes = text.toUtf8();
    if (file.write(bytes) != bytes.size()) {
        const QString reason = file.errorString();
        file.cancelWriting();
        return fail(ErrorCode::Io,
                    REHAB_TR_NOOP("rehab::reporting::ReportText", "Could not write %1: %2"),
                    filePath, reason);
    }
    if (!file.commit())
        return fail(ErrorCode::Io,
                    REHAB_TR_NOOP("rehab::reporting::ReportText", "Could not write %1: %2"),
                    filePath, file.errorString());
    return {};
}

} // namespace rehab::reporting
