// The PDF report: what it says, section by section and in order, its page header (clinic,
// SIMULATED label) and footer (patient id, date of printing, version, page number), and the
// public API. The layout engine (report_layout.h) turns the sections into blocks and pages; the
// charts are in report_charts.cpp.
#include "rehab/reporting/report_document.h"

#include "rehab/motion/clinical_angles.h"
#include "rehab/reporting/body_sides.h"
#include "rehab/reporting/export_privacy.h"
#include "rehab/reporting/report_headline.h"
#include "rehab/reporting/report_text.h"
#include "report_document_impl.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QFont>
#include <QFontDatabase>
#include <QFontMetricsF>
#include <QLocale>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>
#include <QSaveFile>
#include <QTextBoundaryFinder>
#include <QTextLayout>
#include <QTextOption>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>

namespace rehab::reporting {
namespace {

struct CjkFamilies {
    QString simplifiedChinese;
    bool loaded = false;
};

CjkFamilies registerCjkFont() {
    CjkFamilies result;
    const QStringList files = {
        QStringLiteral("/usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc"),
        QStringLiteral("/usr/share/fonts/opentype/noto/NotoSansCJK-Bold.ttc")};
    for (const QString& file : files) {
        if (!QFileInfo::exists(file))
            continue;
        const int id = QFontDatabase::addApplicationFont(file);
        if (id < 0)
            continue;
        result.loaded = true;
        for (const QString& family : QFontDatabase::applicationFontFamilies(id)) {
            if (family.contains(QStringLiteral("SC")) && !family.contains(QStringLiteral("Mono")))
                result.simplifiedChinese = family;
        }
    }
    if (result.simplifiedChinese.isEmpty())
        result.simplifiedChinese = QStringLiteral("Noto Sans CJK SC"); // fontconfig may know it
    return result;
}

} // namespace

using namespace layout;

bool paperSizeFromKey(const QString& key, PaperSize& paper) {
    if (key.compare(QStringLiteral("a4"), Qt::CaseInsensitive) == 0) {
        paper = PaperSize::A4;
        return true;
    }
    if (key.compare(QStringLiteral("letter"), Qt::CaseInsensitive) == 0) {
        paper = PaperSize::Letter;
        return true;
    }
    return false;
}

QStringList reportFontFamilies(const QString& language) {
    // Registering a 20 MB font collection takes a while and the font database is the
    // application's: done once per process.
    static const CjkFamilies cjk = registerCjkFont();
    const QString latin = QStringLiteral("DejaVu Sans");
    // Latin letters and digits come from DejaVu Sans in every language, Chinese characters from
    // Noto Sans CJK SC (the simplified Chinese forms; also for Chinese names or notes in an English
    // or German report). Qt's PDF writer maps Noto CJK's own digits to no text, so a report drawn
    // in Noto alone would show its numbers but lose them to copy, search and pdftotext.
    (void)language;
    return {latin, cjk.simplifiedChinese};
}

QString ReportDocument::Impl::deg(std::optional<double> value, int decimals) const {
    return value ? twoDigits(*value, locale, decimals) : QStringLiteral("–");
}

QString ReportDocument::Impl::percent(std::optional<double> share) const {
    return share ? locale.toString(*share * 100.0, 'f', 0) : QStringLiteral("–");
}

QString ReportDocument::Impl::dateTime(const QDateTime& utc) const {
    if (!utc.isValid())
        return QStringLiteral("–");
    if (content.pseudonymised)
        return QString::number(utc.toLocalTime().date().year());
    return utc.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm"));
}

QString ReportDocument::Impl::date(const QDate& d) const {
    return d.isValid() ? d.toString(Qt::ISODate) : QStringLiteral("–");
}

QString ReportDocument::Impl::normalRange(const AngleSummary& a) const {
    const auto normal = normalRangeDeg(a);
    if (!normal)
        return QStringLiteral("–");
    return twoDigits(normal->first, locale, 0) + QStringLiteral(" – ") +
           twoDigits(normal->second, locale, 0);
}

QString ReportDocument::Impl::duration(double seconds) const {
    const int total = static_cast<int>(std::lround(seconds));
    return ReportText::tr("%1 min %2 s").arg(total / 60).arg(total % 60);
}

QString ReportDocument::Impl::simulatedLabel() const {
    return ReportText::tr("SIMULATED DATA");
}

QString ReportDocument::Impl::reportKind() const {
    return content.isComparison() ? ReportText::tr("Before and after comparison")
                                  : ReportText::tr("Range of motion report");
}

void ReportDocument::Impl::addTitle(Layouter& layouter) const {
    layouter.add(heading(reportKind(), kTitleSize));
    QString subtitle;
    if (content.isComparison()) {
        subtitle = ReportText::tr("Session %1 (%2) compared with session %3 (%4)")
                       .arg(content.session.id)
                       .arg(dateTime(content.session.startedAtUtc))
                       .arg(content.after->id)
                       .arg(dateTime(content.after->startedAtUtc));
    } else {
        subtitle = ReportText::tr("Session %1 of %2")
                       .arg(content.session.id)
                       .arg(dateTime(content.session.startedAtUtc));
    }
    layouter.add(textLine(subtitle, kBodySize, kMuted));
    if (content.anySimulated()) {
        for (const Block& b :
             paragraph(ReportText::tr("This report shows SIMULATED data from the built-in sensor "
                                      "simulator, not measurements of the patient."),
                       pageSize.width() - 2 * kMarginX, kBodySize, kSimulated))
            layouter.add(b);
    }
    layouter.addSpace(6.0);
}

HeadlineAngle ReportDocument::Impl::headlineAngle(const AngleSummary& a, bool comparison,
                                                  const AngleSummary* before) {
    HeadlineAngle h;
    h.channel = channelNameOf(a);
    h.comparison = comparison;
    if (before)
        h.beforeRangeDeg = before->rangeDeg();
    h.minDeg = a.minDeg();
    h.maxDeg = a.maxDeg();
    if (const auto normal = normalRangeDeg(a)) {
        h.normalMinDeg = normal->first;
        h.normalMaxDeg = normal->second;
    }
    return h;
}

void ReportDocument::Impl::addHeadline(Layouter& layouter) const {
    const auto affected = bodySideFromKey(content.patient.affectedSideKey);
    const ReportSession& s = content.after ? *content.after : content.session;
    std::vector<HeadlineAngle> candidates;
    for (const AngleSummary& a : s.angles) {
        const AngleSummary* before =
            content.after ? findAngle(content.session, channelNameOf(a)) : nullptr;
        candidates.push_back(headlineAngle(a, content.after.has_value(), before));
    }
    const double width = pageSize.width() - 2 * kMarginX;
    std::vector<Block> blocks = {heading(headlineTitle(content.isComparison(), affected))};
    const std::vector<HeadlineAngle> chosen = headlineAngles(candidates, affected);
    if (chosen.empty()) {
        for (const Block& b : paragraph(headlineEmptyText(content.isComparison(), affected), width))
            blocks.push_back(b);
    }
    for (const HeadlineAngle& angle : chosen) {
        std::optional<HeadlineAngle> other;
        if (const AngleSummary* o = findAngle(s, otherSideChannel(angle.channel)))
            other = headlineAngle(*o, false, nullptr);
        for (const Block& b :
             paragraph(headlineLine(angle, other, affected, locale), width, kBodySize + 0.5))
            blocks.push_back(b);
    }
    // Title and first line together; the rest follows (it fits page 1 but for a very long
    // list).
    layouter.addGroup(
        {blocks.begin(), blocks.begin() + std::min<std::ptrdiff_t>(2, blocks.size())});
    for (std::size_t i = 2; i < blocks.size(); ++i)
        layouter.add(blocks[i]);
    layouter.addSpace(8.0);
}

void ReportDocument::Impl::addPatient(Layouter& layouter) const {
    const ReportPatient& patient = content.patient;
    std::vector<std::pair<QString, QString>> pairs;
    pairs.emplace_back(ReportText::tr("Patient ID"), patient.clinicId);
    if (!content.pseudonymised) {
        pairs.emplace_back(ReportText::tr("Name"), patient.displayName);
        pairs.emplace_back(ReportText::tr("Date of birth"), date(patient.dateOfBirth));
    }
    pairs.emplace_back(ReportText::tr("Sex"), ReportText::sexName(patient.sexKey));
    pairs.emplace_back(ReportText::tr("Height"),
                       patient.heightM > 0.0 ? ReportText::tr("%1 cm").arg(
                                                   locale.toString(patient.heightM * 100.0, 'f', 0))
                                             : QStringLiteral("–"));
    pairs.emplace_back(ReportText::tr("Affected side"),
                       ReportText::affectedSideName(patient.affectedSideKey));
    if (!content.pseudonymised && !patient.diagnosis.isEmpty())
        pairs.emplace_back(ReportText::tr("Diagnosis"), patient.diagnosis);
    std::vector<Block> blocks = {heading(ReportText::tr("Patient"))};
    for (const Block& b : keyValues(pairs))
        blocks.push_back(b);
    layouter.addGroup(blocks);
    if (content.pseudonymised) {
        for (const Block& b : paragraph(
                 ReportText::tr("Pseudonymised report: the name, date of birth, diagnosis and "
                                "notes are withheld."),
                 pageSize.width() - 2 * kMarginX, kSmallSize, kMuted))
            layouter.add(b);
    }
    layouter.addSpace(6.0);
}

std::vector<std::pair<QString, QString>>
ReportDocument::Impl::sessionFields(const ReportSession& s) const {
    return {
        {ReportText::tr("Session"), QString::number(s.id)},
        {ReportText::tr("Date"), dateTime(s.startedAtUtc)},
        {ReportText::tr("Kind"), ReportText::sessionKindName(s.kindKey)},
        {ReportText::tr("Duration"), duration(s.durationS)},
        {ReportText::tr("Exercise"),
         s.exercise.isEmpty() ? QStringLiteral("–") : ReportText::exerciseName(s.exercise)},
        {ReportText::tr("Clinician"), s.clinician.isEmpty() ? QStringLiteral("–") : s.clinician},
        {ReportText::tr("Data"), s.simulated ? simulatedLabel() : ReportText::tr("Measured")},
        {ReportText::tr("Status"), ReportText::sessionStatusName(s.statusKey)},
        {ReportText::tr("Sensor source"),
         s.sourceDescription.isEmpty() ? QStringLiteral("–") : s.sourceDescription},
        {ReportText::tr("Sampling rate"),
         s.sampleRateHz > 0.0 ? ReportText::tr("%1 Hz").arg(locale.toString(s.sampleRateHz, 'f', 0))
                              : QStringLiteral("–")},
    };
}

void ReportDocument::Impl::addSessions(Layouter& layouter) const {
    if (!content.isComparison()) {
        std::vector<Block> blocks = {heading(ReportText::tr("Session"))};
        for (const Block& b : keyValues(sessionFields(content.session)))
            blocks.push_back(b);
        layouter.addGroup(blocks);
        layouter.addSpace(6.0);
        return;
    }
    const auto before = sessionFields(content.session);
    const auto after = sessionFields(*content.after);
    std::vector<QStringList> rows;
    for (std::size_t i = 0; i < before.size(); ++i)
        rows.push_back({before[i].first, before[i].second, after[i].second});
    addTable(layouter, ReportText::tr("Sessions"),
             {{QString(), 0.24, Qt::AlignLeft},
              {ReportText::tr("Before"), 0.38, Qt::AlignLeft},
              {ReportText::tr("After"), 0.38, Qt::AlignLeft}},
             rows, QString());
    layouter.addSpace(6.0);
}

QStringList ReportDocument::Impl::nodeRow(const ReportNode& node) const {
    QString calibrated = ReportText::tr("No stored calibration");
    QString gyro = QStringLiteral("–");
    QString acc = QStringLiteral("–");
    QString mag = QStringLiteral("–");
    if (node.calibration) {
        const ReportCalibration& c = *node.calibration;
        calibrated = dateTime(c.calibratedAtUtc);
        gyro = c.gyroEstimated
                   ? ReportText::tr("%1 °/s").arg(twoDigits(c.gyroBiasDegPerS, locale, 2))
                   : ReportText::tr("not estimated");
        acc = c.accFitted ? ReportText::tr("%1 m/s² residual, %2 poses")
                                .arg(twoDigits(c.accResidualMPerS2, locale, 3))
                                .arg(c.accPoseCount)
                          : ReportText::tr("not fitted");
        mag = c.magFitted ? ReportText::tr("%1 % spread, %2 % coverage")
                                .arg(twoDigits(c.magResidualPercent, locale, 1))
                                .arg(locale.toString(c.magCoveragePercent, 'f', 0))
                          : ReportText::tr("not fitted");
    }
    return {QString::number(node.nodeId),
            ReportText::segmentName(node.segment),
            node.nodeKey,
            node.postureCalibrated ? ReportText::tr("Posture calibrated")
                                   : ReportText::tr("Assumed aligned"),
            calibrated,
            gyro,
            acc,
            mag};
}

void ReportDocument::Impl::addSetup(Layouter& layouter, const ReportSession& s,
                                    const QString& title) const {
    std::vector<QStringList> rows;
    for (const ReportNode& node : s.nodes)
        rows.push_back(nodeRow(node));
    addTable(layouter, title,
             {{ReportText::tr("Node"), 0.06, Qt::AlignRight},
              {ReportText::tr("Segment"), 0.13, Qt::AlignLeft},
              {ReportText::tr("Sensor"), 0.12, Qt::AlignLeft},
              {ReportText::tr("Mounting"), 0.12, Qt::AlignLeft},
              {ReportText::tr("Calibrated"), 0.13, Qt::AlignLeft},
              {ReportText::tr("Gyroscope bias"), 0.1, Qt::AlignLeft},
              {ReportText::tr("Accelerometer"), 0.17, Qt::AlignLeft},
              {ReportText::tr("Magnetometer"), 0.17, Qt::AlignLeft}},
             rows, ReportText::tr("The session has no stored sensor setup."));
    layouter.addSpace(6.0);
}

std::vector<QString> ReportDocument::Impl::comparisonChannels() const {
    std::vector<QString> channels;
    for (const AngleSummary& a : content.session.angles)
        channels.push_back(channelNameOf(a));
    if (content.after) {
        for (const AngleSummary& a : content.after->angles) {
            if (std::find(channels.begin(), channels.end(), channelNameOf(a)) == channels.end())
                channels.push_back(channelNameOf(a));
        }
    }
    return channels;
}

std::vector<QString> ReportDocument::Impl::chartedChannels() const {
    std::vector<QString> channels = comparisonChannels();
    if (!content.after)
        return channels;
    std::erase_if(channels, [&](const QString& channel) {
        return !moved(findAngle(content.session, channel)) &&
               !moved(findAngle(*content.after, channel));
    });
    return channels;
}

const AngleSummary* ReportDocument::Impl::findAngle(const ReportSession& s,
                                                    const QString& channel) {
    for (const AngleSummary& a : s.angles) {
        if (a.channelName() == channel.toStdString())
            return &a;
    }
    return nullptr;
}

void ReportDocument::Impl::addAngleTable(Layouter& layouter) const {
    std::vector<QStringList> rows;
    if (!content.isComparison()) {
        for (const AngleSummary& a : content.session.angles) {
            rows.push_back(
                {ReportText::angleName(channelNameOf(a)), deg(a.minDeg()), deg(a.maxDeg()),
                 deg(a.rangeDeg()), normalRange(a), percent(a.shareOfNormalRange()),
                 a.outOfRangeS ? twoDigits(*a.outOfRangeS, locale, 1) : QStringLiteral("–")});
        }
        addTable(layouter, ReportText::tr("Range of motion"),
                 {{ReportText::tr("Angle"), 0.3, Qt::AlignLeft},
                  {ReportText::tr("Minimum (°)"), 0.11, Qt::AlignRight},
                  {ReportText::tr("Maximum (°)"), 0.11, Qt::AlignRight},
                  {ReportText::tr("Range (°)"), 0.11, Qt::AlignRight},
                  {ReportText::tr("Normal range, AAOS (°)"), 0.13, Qt::AlignRight},
                  {ReportText::tr("Normal range reached (%)"), 0.12, Qt::AlignRight},
                  {ReportText::tr("Outside normal (s)"), 0.12, Qt::AlignRight}},
                 rows, ReportText::tr("No angle was measured in this session."));
    } else {
        QStringList unmoved;
        for (const QString& channel : comparisonChannels()) {
            const AngleSummary* b = findAngle(content.session, channel);
            const AngleSummary* a = findAngle(*content.after, channel);
            const AngleSummary* limits = b ? b : a;
            QString change = QStringLiteral("–");
            QString changePercent = QStringLiteral("–");
            // Measured in one session only (a protocol step not performed in the other), or
            // moved in one and held still in the other (under kMinRangeForRelativeChangeDeg,
            // what noise and sway give a still joint): the sessions did not do this movement
            // alike, and a change between them would compare different exercises.
            // Held still in both sessions: no row (as on Compare, whose "show all" lists
            // them); they are named in one line under the table instead.
            const motion::PairedMovement pairing =
                motion::pairedMovement(b ? std::optional(b->rangeDeg()) : std::nullopt,
                                       a ? std::optional(a->rangeDeg()) : std::nullopt);
            if (pairing == motion::PairedMovement::HeldStill) {
                unmoved << ReportText::angleName(channel);
                continue;
            }
            const bool once = pairing == motion::PairedMovement::OneSessionOnly;
            const auto rangeText = [&](const AngleSummary* x) {
                return !x || (once && !moved(x)) ? ReportText::tr("not performed")
                                                 : deg(x->rangeDeg());
            };
            if (a && b && !once) {
                const double diff = a->rangeDeg() - b->rangeDeg();
                change =
                    (diff > 0.0 ? QStringLiteral("+") : QString()) + twoDigits(diff, locale, 1);
                if (motion::isMovementRange(b->rangeDeg())) {
                    const double pct = 100.0 * diff / b->rangeDeg();
                    changePercent =
                        (pct > 0.0 ? QStringLiteral("+") : QString()) + twoDigits(pct, locale, 0);
                }
            }
            rows.push_back(
                {ReportText::angleName(channel), b ? deg(b->minDeg()) : QStringLiteral("–"),
                 b ? deg(b->maxDeg()) : QStringLiteral("–"), rangeText(b),
                 a ? deg(a->minDeg()) : QStringLiteral("–"),
                 a ? deg(a->maxDeg()) : QStringLiteral("–"), rangeText(a), change, changePercent,
                 normalRange(*limits), a ? percent(a->shareOfNormalRange()) : QStringLiteral("–")});
        }
        addTable(layouter, ReportText::tr("Range of motion, before and after"),
                 {{ReportText::tr("Angle"), 0.18, Qt::AlignLeft},
                  {ReportText::tr("Before min (°)"), 0.075, Qt::AlignRight},
                  {ReportText::tr("Before max (°)"), 0.075, Qt::AlignRight},
                  {ReportText::tr("Before range (°)"), 0.08, Qt::AlignRight},
                  {ReportText::tr("After min (°)"), 0.075, Qt::AlignRight},
                  {ReportText::tr("After max (°)"), 0.075, Qt::AlignRight},
                  {ReportText::tr("After range (°)"), 0.08, Qt::AlignRight},
                  {ReportText::tr("Change (°)"), 0.08, Qt::AlignRight},
                  {ReportText::tr("Change (%)"), 0.085, Qt::AlignRight},
                  {ReportText::tr("Normal range, AAOS (°)"), 0.1, Qt::AlignRight},
                  {ReportText::tr("Reached after (%)"), 0.085, Qt::AlignRight}},
                 rows,
                 unmoved.isEmpty() ? ReportText::tr("No angle was measured in these sessions.")
                                   : ReportText::tr("No angle moved in these sessions."));
        if (!unmoved.isEmpty()) {
            const QString text =
                ReportText::tr("Not moved in either session (range under %1°): %2.")
                    .arg(locale.toString(motion::kMinRangeForRelativeChangeDeg, 'f', 0),
                         unmoved.join(QStringLiteral(", ")));
            for (const Block& line :
                 paragraph(text, pageSize.width() - 2 * kMarginX, kBodySize, kMuted))
                layouter.add(line);
        }
    }
    layouter.addSpace(8.0);
}

void ReportDocument::Impl::addSideTable(Layouter& layouter) const {
    const ReportSession& s = content.after ? *content.after : content.session;
    const auto affected = bodySideFromKey(content.patient.affectedSideKey);
    std::vector<QString> channels;
    for (const AngleSummary& a : s.angles)
        channels.push_back(channelNameOf(a));
    const std::vector<SidePair> pairs = sidePairs(channels, affected);
    std::vector<QStringList> rows;
    for (const SidePair& pair : pairs) {
        const AngleSummary* first = findAngle(s, pair.first);
        const AngleSummary* second = findAngle(s, pair.second);
        // A motion that stayed still on both sides compares noise: left out, as on Compare.
        if (!motion::isMovementRange(std::max(first->rangeDeg(), second->rangeDeg())))
            continue;
        // The sign of the printed (rounded) difference: never "+0.0" or "-0.0".
        const double diff = std::round(10.0 * (first->rangeDeg() - second->rangeDeg())) / 10.0;
        const auto share = percentOfReference(first->rangeDeg(), second->rangeDeg());
        rows.push_back({ReportText::angleName(pair.first),
                        deg(first->minDeg()) + QStringLiteral(" – ") + deg(first->maxDeg()),
                        deg(first->rangeDeg()),
                        deg(second->minDeg()) + QStringLiteral(" – ") + deg(second->maxDeg()),
                        deg(second->rangeDeg()),
                        (diff > 0.0 ? QStringLiteral("+") : QString()) +
                            twoDigits(diff == 0.0 ? 0.0 : diff, locale, 1),
                        share ? locale.toString(*share, 'f', 0) : QStringLiteral("–")});
    }
    if (rows.empty())
        return; // nothing moved on both sides
    const QString title =
        !affected ? ReportText::tr("Left and right (no affected side recorded)")
        : *affected == BodySide::Right
            ? ReportText::tr("Affected right side, unaffected left side as the reference")
            : ReportText::tr("Affected left side, unaffected right side as the reference");
    const bool ref = affected.has_value();
    addTable(
        layouter, content.after ? ReportText::tr("%1, session after").arg(title) : title,
        {{ref ? ReportText::tr("Angle (affected side)") : ReportText::tr("Angle"), 0.24,
          Qt::AlignLeft},
         {ref ? ReportText::tr("Affected min – max (°)") : ReportText::tr("Left min – max (°)"),
          0.14, Qt::AlignRight},
         {ref ? ReportText::tr("Affected range (°)") : ReportText::tr("Left range (°)"), 0.1,
          Qt::AlignRight},
         {ref ? ReportText::tr("Reference min – max (°)") : ReportText::tr("Right min – max (°)"),
          0.14, Qt::AlignRight},
         {ref ? ReportText::tr("Reference range (°)") : ReportText::tr("Right range (°)"), 0.12,
          Qt::AlignRight},
         {ref ? ReportText::tr("Difference (°)") : ReportText::tr("Left − right (°)"), 0.12,
          Qt::AlignRight},
         {ref ? ReportText::tr("Of the reference (%)") : ReportText::tr("Left of right (%)"), 0.14,
          Qt::AlignRight}},
        rows, QString());
    layouter.addSpace(8.0);
}

void ReportDocument::Impl::addMarkers(Layouter& layouter, const ReportSession& s,
                                      const QString& title) const {
    std::vector<QStringList> rows;
    for (const ReportMarker& m : s.markers)
        rows.push_back({twoDigits(m.timeS, locale, 1), m.label});
    addTable(layouter, title,
             {{ReportText::tr("Time (s)"), 0.15, Qt::AlignRight},
              {ReportText::tr("Marker"), 0.85, Qt::AlignLeft}},
             rows, ReportText::tr("No markers were set in this session."));
    layouter.addSpace(6.0);
}

void ReportDocument::Impl::addNotes(Layouter& layouter, const ReportSession& s,
                                    const QString& title) const {
    const double width = pageSize.width() - 2 * kMarginX;
    if (content.pseudonymised) {
        layouter.addGroup(
            {heading(title),
             textLine(ReportText::tr("Withheld in a pseudonymised report."), kBodySize, kMuted)});
    } else if (s.notes.trimmed().isEmpty()) {
        layouter.addGroup(
            {heading(title), textLine(ReportText::tr("No notes."), kBodySize, kMuted)});
    } else {
        const std::vector<Block> lines = paragraph(s.notes, width);
        layouter.addGroup({heading(title), lines.front()});
        for (std::size_t i = 1; i < lines.size(); ++i)
            layouter.add(lines[i]);
    }
    layouter.addSpace(6.0);
}

void ReportDocument::Impl::layout() {
    const QRectF contentRect(kMarginX, kHeaderTop + kHeaderHeight + kContentGap,
                             pageSize.width() - 2 * kMarginX,
                             pageSize.height() - (kHeaderTop + kHeaderHeight + kContentGap) -
                                 kFooterHeight - kContentGap);
    Layouter layouter(contentRect);
    addTitle(layouter);
    addHeadline(layouter);
    addPatient(layouter);
    addSessions(layouter);
    addAngleTable(layouter);
    addSideTable(layouter);
    addRangeChart(layouter);
    addCurves(layouter);
    addTrend(layouter);
    if (content.isComparison()) {
        addSetup(layouter, content.session,
                 ReportText::tr("Sensor setup and calibration, before (session %1)")
                     .arg(content.session.id));
        addSetup(layouter, *content.after,
                 ReportText::tr("Sensor setup and calibration, after (session %1)")
                     .arg(content.after->id));
        addMarkers(layouter, content.session,
                   ReportText::tr("Markers, before (session %1)").arg(content.session.id));
        addMarkers(layouter, *content.after,
                   ReportText::tr("Markers, after (session %1)").arg(content.after->id));
        addNotes(layouter, content.session,
                 ReportText::tr("Clinician's notes, before (session %1)").arg(content.session.id));
        addNotes(layouter, *content.after,
                 ReportText::tr("Clinician's notes, after (session %1)").arg(content.after->id));
    } else {
        addSetup(layouter, content.session, ReportText::tr("Sensor setup and calibration"));
        addMarkers(layouter, content.session, ReportText::tr("Markers"));
        addNotes(layouter, content.session, ReportText::tr("Clinician's notes"));
    }
    pages = layouter.takePages();
}

void ReportDocument::Impl::paintHeader(QPainter& p) const {
    const QRectF band(kMarginX, kHeaderTop, pageSize.width() - 2 * kMarginX, kHeaderHeight);
    double textLeft = band.left();
    if (!content.clinicLogo.isNull()) {
        const QSizeF logo = QSizeF(content.clinicLogo.size())
                                .scaled(QSizeF(90.0, kHeaderHeight - 6.0), Qt::KeepAspectRatio);
        p.drawImage(QRectF(band.topLeft(), logo), content.clinicLogo);
        textLeft += logo.width() + 8.0;
    }
    const QRectF textRect(textLeft, band.top(), band.right() - textLeft - 130.0,
                          kHeaderHeight - 6.0);
    p.setPen(kInk);
    p.setFont(font(10.5, true));
    p.drawText(textRect, Qt::AlignLeft | Qt::AlignTop,
               content.clinicName.isEmpty() ? ReportText::tr("RehabMotion") : content.clinicName);
    p.setFont(font(kSmallSize));
    p.setPen(kMuted);
    p.drawText(textRect, Qt::AlignLeft | Qt::AlignBottom, reportKind());
    if (content.anySimulated()) {
        const QFont f = font(10.0, true);
        const QString text = simulatedLabel();
        const double w = metrics(f).horizontalAdvance(text) + 14.0;
        const QRectF badge(band.right() - w, band.top() + 2.0, w, 18.0);
        p.setPen(QPen(kSimulated, 1.2));
        p.setBrush(Qt::NoBrush);
        p.drawRect(badge);
        p.setFont(f);
        p.setPen(kSimulated);
        p.drawText(badge, Qt::AlignCenter, text);
    }
    p.setPen(QPen(kRule, 0.8));
    p.drawLine(QPointF(band.left(), band.bottom()), QPointF(band.right(), band.bottom()));
}

void ReportDocument::Impl::paintFooter(QPainter& p, int pageIndex) const {
    const double top = pageSize.height() - kFooterHeight;
    const QRectF band(kMarginX, top, pageSize.width() - 2 * kMarginX, 14.0);
    p.setPen(QPen(kRule, 0.8));
    p.drawLine(QPointF(band.left(), top - 4.0), QPointF(band.right(), top - 4.0));
    p.setFont(font(kSmallSize));
    p.setPen(kMuted);
    const QDateTime printed =
        options.printedAt.isValid() ? options.printedAt : QDateTime::currentDateTime();
    const QString version = options.softwareVersion.isEmpty()
                                ? QCoreApplication::applicationVersion()
                                : options.softwareVersion;
    QString left = ReportText::tr("Patient %1 · Printed %2 · RehabMotion %3")
                       .arg(content.patient.clinicId, dateTime(printed.toUTC()), version);
    if (content.anySimulated())
        left += QStringLiteral(" · ") + simulatedLabel();
    p.drawText(band, Qt::AlignLeft | Qt::AlignVCenter, left);
    p.drawText(band, Qt::AlignRight | Qt::AlignVCenter,
               ReportText::tr("Page %1 of %2").arg(pageIndex + 1).arg(pages.size()));
}

ReportDocument::ReportDocument(ReportContent content, ReportOptions options)
    : m_impl(std::make_unique<Impl>()) {
    m_impl->content = std::move(content);
    m_impl->options = std::move(options);
    m_impl->locale = QLocale(m_impl->options.language);
    m_impl->families = reportFontFamilies(m_impl->options.language);
    m_impl->pageSize = m_impl->options.paper == PaperSize::Letter
                           ? QSizeF(kLetterWidthPt, kLetterHeightPt)
                           : QSizeF(kA4WidthPt, kA4HeightPt);
    m_impl->layout();
}

ReportDocument::~ReportDocument() = default;
ReportDocument::ReportDocument(ReportDocument&&) noexcept = default;
ReportDocument& ReportDocument::operator=(ReportDocument&&) noexcept = default;

int ReportDocument::pageCount() const {
    return static_cast<int>(m_impl->pages.size());
}

QSizeF ReportDocument::pageSizePt() const {
    return m_impl->pageSize;
}

void ReportDocument::paintPage(int pageIndex, QPainter& painter) const {
    if (pageIndex < 0 || pageIndex >= pageCount())
        return;
    painter.save();
    painter.setRenderHint(QPainter::TextAntialiasing, true);
    m_impl->paintHeader(painter);
    for (const PlacedBlock& block : m_impl->pages[static_cast<std::size_t>(pageIndex)]) {
        painter.save();
        block.paint(painter, block.rect);
        painter.restore();
    }
    m_impl->paintFooter(painter, pageIndex);
    painter.restore();
}

QImage ReportDocument::pageImage(int pageIndex, double dotsPerInch) const {
    const double scale = dotsPerInch / 72.0;
    QImage image(static_cast<int>(std::ceil(m_impl->pageSize.width() * scale)),
                 static_cast<int>(std::ceil(m_impl->pageSize.height() * scale)),
                 QImage::Format_ARGB32_Premultiplied);
    image.setDotsPerMeterX(kDotsPerMeterAt72Dpi);
    image.setDotsPerMeterY(kDotsPerMeterAt72Dpi);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.scale(scale, scale);
    paintPage(pageIndex, painter);
    painter.end();
    return image;
}

QString ReportDocument::title() const {
    const ReportContent& c = m_impl->content;
    if (c.isComparison()) {
        return ReportText::tr("RehabMotion comparison, patient %1, sessions %2 and %3")
            .arg(c.patient.clinicId)
            .arg(c.session.id)
            .arg(c.after->id);
    }
    return ReportText::tr("RehabMotion report, patient %1, session %2")
        .arg(c.patient.clinicId)
        .arg(c.session.id);
}

Result<void> ReportDocument::writePdf(const QString& filePath) const {
    if (QFileInfo(filePath).isDir()) {
        return fail(
            ErrorCode::InvalidInput,
            REHAB_TR_NOOP("rehab::reporting::ReportText", "Could not write %1: it is a folder."),
            filePath);
    }
    // QSaveFile renames the finished file over the target, so a failure keeps an earlier report.
    QSaveFile file(filePath);
    // A report leaves the clinic: owner-only (0600), whatever the umask (export_data.h).
    if (!file.open(QIODevice::WriteOnly) || !restrictToOwner(file)) {
        const QString reason = file.errorString();
        file.cancelWriting();
        return fail(ErrorCode::Io,
                    REHAB_TR_NOOP("rehab::reporting::ReportText", "Could not write %1: %2"),
                    filePath, reason);
    }
    {
        QPdfWriter writer(&file);
        writer.setResolution(72);
        writer.setPageSize(QPageSize(m_impl->options.paper == PaperSize::Letter ? QPageSize::Letter
                                                                                : QPageSize::A4));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0), QPageLayout::Point);
        writer.setTitle(title());
        const QString version = m_impl->options.softwareVersion.isEmpty()
                                    ? QCoreApplication::applicationVersion()
                                    : m_impl->options.softwareVersion;
        writer.setCreator(QStringLiteral("RehabMotion %1").arg(version));
        QPainter painter;
        if (!painter.begin(&writer)) {
            file.cancelWriting();
            return fail(ErrorCode::Io,
                        REHAB_TR_NOOP("rehab::reporting::ReportText",
                                      "Could not write %1: the PDF could not be started."),
                        filePath);
        }
        for (int i = 0; i < pageCount(); ++i) {
            if (i > 0)
                writer.newPage();
            paintPage(i, painter);
        }
        painter.end();
    }
    if (!file.commit()) {
        return fail(ErrorCode::Io,
                    REHAB_TR_NOOP("rehab::reporting::ReportText", "Could not write %1: %2"),
                    filePath, file.errorString());
    }
    return {};
}

} // namespace rehab::reporting
