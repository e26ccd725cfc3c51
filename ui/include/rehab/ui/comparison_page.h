// The Compare page: two sessions of the current patient side by side, as the physiotherapist shows
// them to the patient and writes them in the report. A table of every angle measured in both (range
// before and after, change in degrees and percent, the normal range (AAOS) and the share of it
// reached), a grouped bar chart of before / after / normal, the curves of one angle of both
// sessions overlaid, the trend of one angle over all of the patient's sessions, and left vs right:
// each motion measured on both sides, the affected side next to the unaffected one (the
// patient's own reference) with their difference. The affected side is the patient record's,
// or another chosen for this comparison.
#pragma once

#include "rehab/session/comparison_queries.h"
#include "rehab/session/records.h"

#include <QWidget>
#include <cstdint>
#include <optional>
#include <vector>

QT_BEGIN_NAMESPACE
class QHorizontalBarSeries;
class QChart;
class QChartView;
class QCheckBox;
class QComboBox;
class QLabel;
class QLineSeries;
class QPushButton;
class QScatterSeries;
class QTableWidget;
class QTabWidget;
QT_END_NAMESPACE

namespace rehab::ui {

class WorkstationContext;

class ComparisonPage : public QWidget {
    Q_OBJECT
public:
    /// Columns of table().
    enum Column {
        AngleColumn,
        BeforeRangeColumn, ///< range of motion before, degrees (0.1)
        BeforeExtremesColumn,
        AfterRangeColumn, ///< range of motion after, degrees (0.1)
        AfterExtremesColumn,
        ChangeDegColumn,     ///< after - before, degrees (0.1), signed
        ChangePercentColumn, ///< relative to before, percent (0.1), signed
        NormalRangeColumn,   ///< the normal range (AAOS), degrees
        BeforeShareColumn,   ///< share of the normal range reached before, percent
        AfterShareColumn,
        ColumnCount
    };

    /// Columns of sidesTable(): "first" is the affected side (the left one when none is set),
    /// "second" the unaffected side, the reference.
    enum SideColumn {
        SideAngleColumn, ///< the first side's angle
        FirstBeforeColumn,
        SecondBeforeColumn,
        FirstAfterColumn,
        SecondAfterColumn,
        SideDifferenceColumn, ///< first - second after, degrees (0.1), signed
        SidePercentColumn,    ///< first as a share of second after, percent
        SideColumnCount
    };
    /// Items of affectedSideCombo() (its item data).
    enum SideChoice { SideFromRecord = -1, SideLeft, SideRight, SideNeither };

    explicit ComparisonPage(WorkstationContext& context, QWidget* parent = nullptr);
    ~ComparisonPage() override;

    // Object names the tests find these parts by (findChild); keep them stable:
    // - "beforeSessionCombo" (QComboBox)
    // - "afterSessionCombo" (QComboBox)
    // - "latestPairButton" (QPushButton)
    // - "comparisonStatus" (QLabel): What is compared, or why nothing is.
    // - "comparisonSimulated" (QLabel): Visible when either session holds simulated data.
    // - "comparisonTable" (QTableWidget)
    // - "comparisonHeadline" (QLabel): The result in plain words: the affected side's largest
    //   changes (or every side's when the patient's record names none), with the normal range and
    //   the other side's range.
    // - "showAllAnglesCheck" (QCheckBox): Shows the rows of the angles that did not move (folded
    //   away by default).
    // - "comparisonCharts" (QTabWidget)
    // - "comparisonBarSeries" (QHorizontalBarSeries): in the chart of "comparisonBarChart"; Before
    //   / after / normal bars of the angles that moved (a range of at least
    //   motion::kMinRangeForRelativeChangeDeg in either session), in barCategories() order.
    // - "curveChannelCombo" (QComboBox)
    // - "beforeCurve" (QLineSeries): in the chart of "comparisonCurveChart"
    // - "afterCurve" (QLineSeries): in the chart of "comparisonCurveChart"
    // - "curveNormalMin" (QLineSeries): in the chart of "comparisonCurveChart"; The curves' normal
    //   range (AAOS) of the angle, dashed lines at its published bounds (no points for a direction
    //   without a published value).
    // - "curveNormalMax" (QLineSeries): in the chart of "comparisonCurveChart"
    // - "trendChannelCombo" (QComboBox)
    // - "sidesTable" (QTableWidget): Left vs right of the motions measured on both sides (the "Left
    //   / right" tab).
    // - "affectedSideChoice" (QComboBox): The affected side of this comparison: the patient
    //   record's, or another chosen here.
    // - "sidesLabel" (QLabel): What the left/right table compares (which side is the reference).
    // - "trendSeries" (QLineSeries): in the chart of "comparisonTrendChart"; One point per session
    //   that measured the trend channel: x = start (ms since epoch), y = range.
    /// Sorts the table by a column's values (what a click on its header does).
    void sortBy(int column, Qt::SortOrder order);
    /// The bars' angle names, bottom to top (the table's order read from the top).
    QStringList barCategories() const { return m_barCategories; }
    /// The bar chart's title: per angle, or per protocol step when both sessions have one.
    QString barTitle() const;
    /// Comparing by protocol step, each curve is the angle over its step in that session, time
    /// from the step's start; otherwise over the whole session, time from its start.
    QString curveTitle() const;
    /// What the left/right table compares: m_comparison's rows, and comparing by protocol step
    /// the other side of each step's movement over that step when the protocol lacks it.
    const std::vector<storage::AngleComparison>& sideAngles() const { return m_sideAngles; }
    /// The affected side chosen for this comparison as the patient record's key ("left",
    /// "right", "none"); nullopt when the record's applies.
    std::optional<QString> affectedSideKeyOverride() const;

    /// The comparison shown (empty angles when none).
    const storage::SessionComparison& comparison() const { return m_comparison; }
    /// A session the latest pair may pick: complete (not interrupted) and at least
    /// kMinComparableSessionS long in measured frames.
    static bool isComparable(const storage::SessionRecord& session);
    /// Shorter sessions measure a movement or two at most: not a basis for a before/after.
    static constexpr double kMinComparableSessionS = 3.0;

public Q_SLOTS:
    /// Shows the comparison of two sessions (switching to their patient if needed); false with a
    /// message in statusLabel() when it cannot be made.
    bool compare(std::int64_t beforeSessionId, std::int64_t afterSessionId);
    /// Chooses the latest pre-treatment and the latest post-treatment session of the patient that
    /// isComparable(); false, saying so, when the patient lacks one of them.
    bool compareLatestPrePostPair();
    /// Reads the current patient's sessions into the choosers again.
    void reloadSessions();

public:
    /// True while the curves or the trend last asked for are still being read (their charts'
    /// titles say so); curvesShown() and trendShown() follow.
    bool readingCharts() const {
        return m_curveShownGeneration != m_curveGeneration ||
               m_trendShownGeneration != m_trendGeneration;
    }

Q_SIGNALS:
    /// The comparison shown changed (another pair, or none: comparison().beforeSessionId is 0).
    /// The table, the bars and the sides are filled then; the curves and the trend are read off
    /// the window's thread and follow with curvesShown() and trendShown().
    void comparisonChanged();
    /// The Curves tab shows what was last asked for (or why it could not be read).
    void curvesShown();
    /// The Trend tab shows what was last asked for (or why it could not be read).
    void trendShown();

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    void refresh();
    void fillTable();
    void fillHeadline();
    void orderAffectedSideFirst();
    void applyFolding();
    std::optional<storage::AffectedSide> affectedSide() const;
    static double sortKey(const storage::AngleComparison& angle, int column);
    void fillBarChart();
    void fillSideAngles();
    void fillSidesTable();
    void fillChannelCombos();
    /// Asks for the curves of the chosen angle (read on the worker thread; showCurves() then).
    void updateCurves();
    void showCurves(const QString& channel, const storage::AngleSeries& beforeSeries,
                    const storage::AngleSeries& afterSeries);
    /// Asks for the trend of the chosen angle (read on the worker thread; showTrend() then).
    void updateTrend();
    void showTrend(const QString& channel, const session::ComparisonQueries::TrendResult& trend);
    void clearResults(const QString& why);
    const storage::SessionRecord* sessionById(std::int64_t id) const;
    QString sessionText(const storage::SessionRecord& session) const;
    std::optional<std::int64_t> chosen(const QComboBox* combo) const;

    WorkstationContext& m_context;
    std::vector<storage::SessionRecord> m_sessions; // of the current patient, newest first
    storage::SessionComparison m_comparison;
    std::vector<storage::AngleComparison> m_sideAngles; // see sideAngles()
    bool m_updating = false;
    /// Counts the curve and trend requests: an answer to an older one is stale and dropped.
    std::uint64_t m_curveGeneration = 0;
    std::uint64_t m_curveShownGeneration = 0;
    std::uint64_t m_trendGeneration = 0;
    std::uint64_t m_trendShownGeneration = 0;

    QLabel* m_beforeLabel = nullptr;
    QLabel* m_afterLabel = nullptr;
    QComboBox* m_beforeCombo = nullptr;
    QComboBox* m_afterCombo = nullptr;
    QPushButton* m_latestPairButton = nullptr;
    QLabel* m_status = nullptr;
    QLabel* m_simulated = nullptr;
    QTableWidget* m_table = nullptr;
    QLabel* m_headline = nullptr;
    QCheckBox* m_showAll = nullptr;
    int m_sortColumn = -1;
    Qt::SortOrder m_sortOrder = Qt::DescendingOrder;
    QTabWidget* m_tabs = nullptr;

    QChart* m_barChart = nullptr;
    QChartView* m_barView = nullptr;
    QHorizontalBarSeries* m_barSeries = nullptr;
    QStringList m_barCategories;

    QLabel* m_curveLabel = nullptr;
    QComboBox* m_curveChannel = nullptr;
    QChart* m_curveChart = nullptr;
    QChartView* m_curveView = nullptr;
    QLineSeries* m_beforeCurve = nullptr;
    QLineSeries* m_afterCurve = nullptr;
    QLineSeries* m_curveNormalMin = nullptr;
    QLineSeries* m_curveNormalMax = nullptr;

    QLabel* m_trendLabel = nullptr;
    QComboBox* m_trendChannel = nullptr;
    QChart* m_trendChart = nullptr;
    QChartView* m_trendView = nullptr;
    QLineSeries* m_trendSeries = nullptr;
    QScatterSeries* m_trendPoints = nullptr;
    QLineSeries* m_trendNormal = nullptr;

    QComboBox* m_sideChoice = nullptr;
    QLabel* m_sideChoiceLabel = nullptr;
    QLabel* m_sidesLabel = nullptr;
    QTableWidget* m_sidesTable = nullptr;
};

} // namespace rehab::ui
