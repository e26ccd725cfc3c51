// The report document's inside: what a report says, section by section, laid out with the
// layout engine (report_layout.h). Sections in report_document.cpp, charts in report_charts.cpp.
// Private to rehab_reporting.
#pragma once

#include "rehab/reporting/report_document.h"
#include "rehab/reporting/report_headline.h"
#include "report_layout.h"

#include <QDate>
#include <QDateTime>

namespace rehab::reporting {

using layout::Block;
using layout::Column;
using layout::Layouter;
using layout::PlacedBlock;

struct ReportDocument::Impl : layout::Typesetter {
    ReportContent content;
    ReportOptions options;
    QLocale locale;
    std::vector<std::vector<PlacedBlock>> pages;

    // Formatting ---------------------------------------------------------------------------
    QString deg(std::optional<double> value, int decimals = 1) const;
    QString percent(std::optional<double> share) const;
    // ISO 8601 in every language (never the locale's short format, whose "12/04/61" reads as a
    // different day in another country); a pseudonymised report prints the year of every date only
    // (HIPAA Safe Harbor, 45 CFR 164.514(b)(2)(i)(C); docs/reliability.md).
    QString dateTime(const QDateTime& utc) const;
    QString date(const QDate& d) const;
    QString normalRange(const AngleSummary& a) const;
    QString duration(double seconds) const;
    QString reportKind() const;
    QString simulatedLabel() const;
    // Sections -----------------------------------------------------------------------------
    void addTitle(Layouter& layouter) const;
    /// `comparison`: the report compares two sessions, and `before` is the angle in the first
    /// (nullptr where it did not measure it).
    static HeadlineAngle headlineAngle(const AngleSummary& a, bool comparison,
                                       const AngleSummary* before);
    /// The result first: the affected side's changes (or, for one session, its ranges) in plain
    /// words with the normal range and the unaffected side, before any table.
    void addHeadline(Layouter& layouter) const;
    void addPatient(Layouter& layouter) const;
    std::vector<std::pair<QString, QString>> sessionFields(const ReportSession& s) const;
    void addSessions(Layouter& layouter) const;
    QStringList nodeRow(const ReportNode& node) const;
    void addSetup(Layouter& layouter, const ReportSession& s, const QString& title) const;
    /// The channels of the comparison: those of the session before, then any only after.
    std::vector<QString> comparisonChannels() const;
    /// comparisonChannels() without, in a comparison, the angles held still in both sessions
    /// (the angle table names those in one line under it).
    std::vector<QString> chartedChannels() const;
    /// Measured and moved (motion::isMovementRange) in that session.
    static bool moved(const AngleSummary* x) { return x && motion::isMovementRange(x->rangeDeg()); }
    static const AngleSummary* findAngle(const ReportSession& s, const QString& channel);
    void addAngleTable(Layouter& layouter) const;
    /// Left vs right of every motion measured on both sides that moved on either: the affected
    /// side next to the unaffected one, the patient's own reference (the session after, in a
    /// comparison). No section when there is none.
    void addSideTable(Layouter& layouter) const;
    // Charts -------------------------------------------------------------------------------
    static void drawLegend(QPainter& p, QPointF at, const QFont& f,
                           const std::vector<std::pair<QColor, QString>>& entries);
    /// Bars of the range reached per angle over the normal range: one row block per angle under
    /// a header with the degree axis.
    void addRangeChart(Layouter& layouter) const;
    struct Axis {
        double lo = 0.0;
        double hi = 1.0;
        double step = 1.0;
    };
    static Axis axisFor(double lo, double hi, int ticks);
    /// One chart of an angle's curve (or the two curves of a comparison) over time.
    Block curveChart(const QString& channel, const ReportCurve* before, const ReportCurve* after,
                     const AngleSummary* limits, const std::vector<ReportMarker>& markers) const;
    static const ReportCurve* findCurve(const ReportSession& s, const QString& channel);
    void addCurves(Layouter& layouter) const;
    void addTrend(Layouter& layouter) const;
    void addMarkers(Layouter& layouter, const ReportSession& s, const QString& title) const;
    void addNotes(Layouter& layouter, const ReportSession& s, const QString& title) const;
    void layout();
    // Page furniture -----------------------------------------------------------------------
    void paintHeader(QPainter& p) const;
    void paintFooter(QPainter& p, int pageIndex) const;
};

} // namespace rehab::reporting
