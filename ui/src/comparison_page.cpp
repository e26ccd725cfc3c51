// The Compare page: choosers, the table of angles, and the bar, curve and trend charts.
#include "rehab/ui/comparison_page.h"

#include "rehab/motion/clinical_angles.h"
#include "rehab/motion/normative_ranges.h"
#include "rehab/motion/units.h"
#include "rehab/reporting/body_sides.h"
#include "rehab/reporting/report_headline.h"
#include "rehab/reporting/report_text.h"
#include "rehab/storage/database.h"
#include "rehab/ui/angle_chart.h"
#include "rehab/ui/capture_page.h"
#include "rehab/ui/eliding_combo_box.h"
#include "rehab/ui/workstation_context.h"

#include <QAbstractItemView>
#include <QBarCategoryAxis>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QDateTimeAxis>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QHorizontalBarSeries>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLocale>
#include <QPen>
#include <QPushButton>
#include <QScatterSeries>
#include <QSignalBlocker>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace rehab::ui {
namespace {

// More points than a chart a few hundred pixels wide can show only cost drawing time.
constexpr std::size_t kMaxCurvePoints = 4000;

const QColor kBeforeColor(0x5b, 0x7d, 0xb1);
const QColor kAfterColor(0xe0, 0x8a, 0x1e);
const QColor kNormalColor(0x9e, 0x9e, 0x9e);

std::optional<motion::AngleChannel> channelOf(const QString& name) {
    const QByteArray utf8 = name.toUtf8();
    return motion::angleChannelFromName(std::string_view(utf8.constData(), utf8.size()));
}

/// The clinician's name of a stored channel; a channel this program does not know keeps its key.
QString channelLabel(const QString& name) {
    const auto channel = channelOf(name);
    return channel ? angleChannelLabel(*channel) : name;
}

/// The published normal range of a channel (AAOS, normative_ranges.h), degrees: the same range the
/// stored summaries' share of normal is taken of. None where a direction has no published value.
std::optional<std::pair<double, double>> normalLimitsDeg(const QString& name) {
    const auto channel = channelOf(name);
    if (!channel) {
        return std::nullopt;
    }
    const motion::AngleLimit& normal = motion::normativeRange(*channel).normal;
    if (!std::isfinite(normal.minRad) || !std::isfinite(normal.maxRad)) {
        return std::nullopt;
    }
    return std::pair{motion::radToDeg(normal.minRad), motion::radToDeg(normal.maxRad)};
}

QString number(double value, int decimals = 1) {
    return QLocale().toString(value, 'f', decimals);
}

/// The published normal range as the table prints it: "-30 to 120"; a direction without a
/// published value is "–" ("– to 180" for shoulder abduction), no value at all is "–".
QString normalRangeText(const QString& name) {
    const auto channel = channelOf(name);
    if (!channel) {
        return QStringLiteral("–");
    }
    const motion::AngleLimit& normal = motion::normativeRange(*channel).normal;
    if (!std::isfinite(normal.minRad) && !std::isfinite(normal.maxRad)) {
        return QStringLiteral("–");
    }
    const auto bound = [](double rad) {
        return std::isfinite(rad) ? number(motion::radToDeg(rad), 0) : QStringLiteral("–");
    };
    return ComparisonPage::tr("%1 to %2").arg(bound(normal.minRad), bound(normal.maxRad));
}

QString signedNumber(double value, int decimals = 1) {
    const double scale = std::pow(10.0, decimals);
    const double rounded = std::round(value * scale) / scale;
    if (rounded == 0.0) {
        return number(0.0, decimals); // no "-0.0"
    }
    return (rounded > 0.0 ? QStringLiteral("+") : QString()) + number(rounded, decimals);
}

QString extremes(const storage::AngleSummary& summary) {
    if (!summary.minDeg || !summary.maxDeg) {
        return QStringLiteral("–");
    }
    return ComparisonPage::tr("%1 to %2").arg(number(*summary.minDeg), number(*summary.maxDeg));
}

std::optional<double> shareOfNormal(const storage::AngleSummary& summary) {
    if (summary.shareOfNormalRange) {
        return summary.shareOfNormalRange;
    }
    const auto limits = normalLimitsDeg(summary.channel);
    if (!limits || limits->second <= limits->first) {
        return std::nullopt;
    }
    return summary.rangeDeg() / (limits->second - limits->first);
}

QTableWidgetItem* cell(const QString& text, Qt::Alignment alignment = Qt::AlignRight) {
    auto* item = new QTableWidgetItem(text);
    item->setTextAlignment(alignment | Qt::AlignVCenter);
    return item;
}

void setSeriesPoints(QLineSeries* series, const storage::AngleSeries& angles) {
    QList<QPointF> points;
    const std::size_t n = std::min(angles.timeS.size(), angles.valuesRad.size());
    const std::size_t stride =
        std::max<std::size_t>(1, (n + kMaxCurvePoints - 1) / kMaxCurvePoints);
    points.reserve(static_cast<qsizetype>(n / stride + 1));
    for (std::size_t i = 0; i < n; i += stride) {
        points.append(QPointF(angles.timeS[i], motion::radToDeg(angles.valuesRad[i])));
    }
    series->replace(points);
}

void removeAxes(QChart* chart) {
    for (QAbstractAxis* axis : chart->axes()) {
        chart->removeAxis(axis);
        delete axis;
    }
}

} // namespace

ComparisonPage::ComparisonPage(WorkstationContext& context, QWidget* parent)
    : QWidget(parent)
    , m_context(context) {
    setObjectName(QStringLiteral("comparisonPage"));

    m_beforeLabel = new QLabel(this);
    m_beforeCombo = new ElidingComboBox(this);
    m_beforeCombo->setObjectName(QStringLiteral("beforeSessionCombo"));
    m_afterLabel = new QLabel(this);
    m_afterCombo = new ElidingComboBox(this);
    m_afterCombo->setObjectName(QStringLiteral("afterSessionCombo"));
    // Long session titles end in "…" rather than widening the window past a laptop screen (the
    // tool tip and the open list, reloadSessions(), show them whole).
    for (QComboBox* combo : {m_beforeCombo, m_afterCombo}) {
        combo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        combo->setMinimumContentsLength(28);
        combo->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    }
    m_latestPairButton = new QPushButton(this);
    m_latestPairButton->setObjectName(QStringLiteral("latestPairButton"));
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("comparisonStatus"));
    m_status->setWordWrap(true);
    m_simulated = new QLabel(this);
    m_simulated->setObjectName(QStringLiteral("comparisonSimulated"));
    m_simulated->setWordWrap(true);
    m_simulated->setStyleSheet(QStringLiteral(
        "QLabel { background: #fff3cd; color: #7a4b00; padding: 4px; font-weight: bold; }"));
    m_simulated->hide();

    m_headline = new QLabel(this);
    m_headline->setObjectName(QStringLiteral("comparisonHeadline"));
    m_headline->setWordWrap(true);
    m_headline->setTextFormat(Qt::PlainText);
    QFont headlineFont = m_headline->font();
    headlineFont.setPointSizeF(headlineFont.pointSizeF() * 1.15);
    headlineFont.setBold(true);
    m_headline->setFont(headlineFont);
    m_headline->hide();
    m_showAll = new QCheckBox(this);
    m_showAll->setObjectName(QStringLiteral("showAllAnglesCheck"));
    m_showAll->hide();
    connect(m_showAll, &QCheckBox::toggled, this, [this] { applyFolding(); });

    m_table = new QTableWidget(0, ColumnCount, this);
    m_table->setObjectName(QStringLiteral("comparisonTable"));
    // Sorted by the page (sortBy()): a click on a header sorts by that column's value, not its
    // text, a second click reverses.
    m_table->horizontalHeader()->setSectionsClickable(true);
    m_table->horizontalHeader()->setSortIndicatorShown(true);
    connect(m_table->horizontalHeader(), &QHeaderView::sectionClicked, this, [this](int column) {
        const Qt::SortOrder order = column == m_sortColumn && m_sortOrder == Qt::DescendingOrder
                                        ? Qt::AscendingOrder
                                        : Qt::DescendingOrder;
        sortBy(column, order);
    });
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->horizontalHeader()->setStretchLastSection(true);

    // Bar chart: before / after / normal per angle, horizontal so that the names read whole.
    m_barSeries = new QHorizontalBarSeries;
    m_barChart = new QChart;
    m_barChart->addSeries(m_barSeries);
    // Beside the bars, not under them: every pixel of height goes to the groups, whose names Qt
    // Charts cuts to "..." when a group is lower than a line of text (Chinese, six groups,
    // 1280x800).
    m_barChart->legend()->setAlignment(Qt::AlignRight);
    m_barView = new QChartView(m_barChart, this);
    m_barView->setObjectName(QStringLiteral("comparisonBarChart"));
    m_barView->setRenderHint(QPainter::Antialiasing);

    // Curves of one angle of both sessions, on each session's own clock.
    m_curveLabel = new QLabel(this);
    m_curveChannel = new QComboBox(this);
    m_curveChannel->setObjectName(QStringLiteral("curveChannelCombo"));
    m_beforeCurve = new QLineSeries;
    m_beforeCurve->setPen(QPen(kBeforeColor, 2));
    m_afterCurve = new QLineSeries;
    m_afterCurve->setPen(QPen(kAfterColor, 2));
    m_curveChart = new QChart;
    m_curveNormalMin = new QLineSeries;
    m_curveNormalMax = new QLineSeries;
    for (QLineSeries* line : {m_curveNormalMin, m_curveNormalMax}) {
        line->setPen(QPen(kNormalColor, 1.5, Qt::DashLine));
        m_curveChart->addSeries(line);
    }
    m_curveChart->addSeries(m_beforeCurve);
    m_curveChart->addSeries(m_afterCurve);
    // One legend entry names both dashed lines.
    for (QLegendMarker* marker : m_curveChart->legend()->markers(m_curveNormalMax)) {
        marker->setVisible(false);
    }
    m_curveChart->legend()->setAlignment(Qt::AlignBottom);
    m_curveView = new QChartView(m_curveChart, this);
    m_curveView->setObjectName(QStringLiteral("comparisonCurveChart"));
    m_curveView->setRenderHint(QPainter::Antialiasing);
    auto* curvePage = new QWidget(this);
    auto* curveLayout = new QVBoxLayout(curvePage);
    auto* curveRow = new QHBoxLayout;
    curveRow->addWidget(m_curveLabel);
    curveRow->addWidget(m_curveChannel);
    curveRow->addStretch(1);
    curveLayout->addLayout(curveRow);
    curveLayout->addWidget(m_curveView, 1);

    // Trend of one angle over all sessions of the patient.
    m_trendLabel = new QLabel(this);
    m_trendChannel = new QComboBox(this);
    m_trendChannel->setObjectName(QStringLiteral("trendChannelCombo"));
    m_trendSeries = new QLineSeries;
    m_trendSeries->setPen(QPen(kAfterColor, 2));
    m_trendPoints = new QScatterSeries;
    m_trendPoints->setMarkerSize(9.0);
    m_trendPoints->setColor(kAfterColor);
    m_trendNormal = new QLineSeries;
    m_trendNormal->setPen(QPen(kNormalColor, 1.5, Qt::DashLine));
    m_trendChart = new QChart;
    m_trendChart->addSeries(m_trendSeries);
    m_trendChart->addSeries(m_trendPoints);
    m_trendChart->addSeries(m_trendNormal);
    m_trendChart->legend()->setAlignment(Qt::AlignBottom);
    // The dots are the line's sessions; one legend entry names both.
    for (QLegendMarker* marker : m_trendChart->legend()->markers(m_trendPoints)) {
        marker->setVisible(false);
    }
    m_trendView = new QChartView(m_trendChart, this);
    m_trendView->setObjectName(QStringLiteral("comparisonTrendChart"));
    m_trendView->setRenderHint(QPainter::Antialiasing);
    auto* trendPage = new QWidget(this);
    auto* trendLayout = new QVBoxLayout(trendPage);
    auto* trendRow = new QHBoxLayout;
    trendRow->addWidget(m_trendLabel);
    trendRow->addWidget(m_trendChannel);
    trendRow->addStretch(1);
    trendLayout->addLayout(trendRow);
    trendLayout->addWidget(m_trendView, 1);

    // Left vs right: the unaffected side as the patient's own reference.
    m_sideChoiceLabel = new QLabel(this);
    m_sideChoice = new QComboBox(this);
    m_sideChoice->setObjectName(QStringLiteral("affectedSideChoice"));
    for (const int choice : {SideFromRecord, SideLeft, SideRight, SideNeither}) {
        m_sideChoice->addItem(QString(), choice);
    }
    m_sidesLabel = new QLabel(this);
    m_sidesLabel->setObjectName(QStringLiteral("sidesLabel"));
    m_sidesLabel->setWordWrap(true);
    m_sidesTable = new QTableWidget(0, SideColumnCount, this);
    m_sidesTable->setObjectName(QStringLiteral("sidesTable"));
    m_sidesTable->verticalHeader()->hide();
    m_sidesTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_sidesTable->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_sidesTable->horizontalHeader()->setStretchLastSection(true);
    auto* sidesPage = new QWidget(this);
    auto* sidesLayout = new QVBoxLayout(sidesPage);
    auto* sidesRow = new QHBoxLayout;
    sidesRow->addWidget(m_sideChoiceLabel);
    sidesRow->addWidget(m_sideChoice);
    sidesRow->addStretch(1);
    sidesLayout->addLayout(sidesRow);
    sidesLayout->addWidget(m_sidesLabel);
    sidesLayout->addWidget(m_sidesTable, 1);
    connect(m_sideChoice, &QComboBox::currentIndexChanged, this, [this] {
        if (!m_updating) {
            refresh();
        }
    });

    m_tabs = new QTabWidget(this);
    m_tabs->setObjectName(QStringLiteral("comparisonCharts"));
    m_tabs->addTab(m_barView, QString());
    m_tabs->addTab(curvePage, QString());
    m_tabs->addTab(trendPage, QString());
    m_tabs->addTab(sidesPage, QString());

    auto* choosers = new QHBoxLayout;
    choosers->addWidget(m_beforeLabel);
    choosers->addWidget(m_beforeCombo, 1);
    choosers->addWidget(m_afterLabel);
    choosers->addWidget(m_afterCombo, 1);
    choosers->addWidget(m_latestPairButton);
    auto* tableBox = new QWidget(this);
    auto* tableLayout = new QVBoxLayout(tableBox);
    tableLayout->setContentsMargins(0, 0, 0, 0);
    tableLayout->addWidget(m_table, 1);
    tableLayout->addWidget(m_showAll);
    auto* splitter = new QSplitter(Qt::Vertical, this);
    splitter->addWidget(tableBox);
    splitter->addWidget(m_tabs);
    splitter->setStretchFactor(0, 2);
    splitter->setStretchFactor(1, 3);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(choosers);
    layout->addWidget(m_simulated);
    layout->addWidget(m_status);
    layout->addWidget(m_headline);
    layout->addWidget(splitter, 1);

    connect(m_beforeCombo, &QComboBox::currentIndexChanged, this, [this] {
        if (!m_updating) {
            refresh();
        }
    });
    connect(m_afterCombo, &QComboBox::currentIndexChanged, this, [this] {
        if (!m_updating) {
            refresh();
        }
    });
    connect(m_latestPairButton, &QPushButton::clicked, this,
            &ComparisonPage::compareLatestPrePostPair);
    connect(m_curveChannel, &QComboBox::currentIndexChanged, this, [this] {
        if (!m_updating) {
            updateCurves();
        }
    });
    connect(m_trendChannel, &QComboBox::currentIndexChanged, this, [this] {
        if (!m_updating) {
            updateTrend();
        }
    });
    // Choosing a row of the table shows that angle's curves and trend.
    connect(m_table, &QTableWidget::currentCellChanged, this, [this](int row) {
        const QTableWidgetItem* item = row >= 0 ? m_table->item(row, AngleColumn) : nullptr;
        if (item == nullptr) {
            return;
        }
        const QString channel = item->data(Qt::UserRole).toString();
        if (const int i = m_curveChannel->findData(channel); i >= 0) {
            m_curveChannel->setCurrentIndex(i);
        }
        if (const int i = m_trendChannel->findData(channel); i >= 0) {
            m_trendChannel->setCurrentIndex(i);
        }
    });

    connect(&m_context, &WorkstationContext::currentPatientChanged, this,
            &ComparisonPage::reloadSessions);
    connect(&m_context, &WorkstationContext::sessionsChanged, this,
            &ComparisonPage::reloadSessions);
    connect(&m_context, &WorkstationContext::comparisonRequested, this,
            [this](qint64 before, qint64 after) {
                compare(before, after);
                // Shown even when the comparison failed: the page says why.
                m_context.requestPage(WorkstationPage::Compare);
            });

    retranslate();
    reloadSessions();
}

ComparisonPage::~ComparisonPage() = default;

void ComparisonPage::retranslate() {
    m_beforeLabel->setText(tr("Before:"));
    m_beforeCombo->setToolTip(tr("The session measured before the treatment"));
    m_afterLabel->setText(tr("After:"));
    m_afterCombo->setToolTip(tr("The session measured after the treatment"));
    m_latestPairButton->setText(tr("Latest pre/post pair"));
    m_latestPairButton->setToolTip(
        tr("Compare the latest pre-treatment session with the latest post-treatment session"));
    m_table->setHorizontalHeaderLabels(
        {tr("Angle"), tr("Before: range (°)"), tr("Before: min to max (°)"), tr("After: range (°)"),
         tr("After: min to max (°)"), tr("Change (°)"), tr("Change (%)"),
         tr("Normal range, AAOS (°)"), tr("Normal reached before"), tr("Normal reached after")});
    m_tabs->setTabText(0, tr("Before / after / normal"));
    m_tabs->setTabText(1, tr("Curves"));
    m_tabs->setTabText(2, tr("Trend"));
    m_tabs->setTabText(3, tr("Left / right"));
    m_sideChoiceLabel->setText(tr("Affected side:"));
    m_sideChoice->setToolTip(tr("The side the treatment is for; the other side is the patient's "
                                "own reference. Chosen here for this comparison only."));
    for (int i = 0; i < m_sideChoice->count(); ++i) {
        switch (m_sideChoice->itemData(i).toInt()) {
        case SideFromRecord:
            m_sideChoice->setItemText(i, tr("As in the patient record"));
            break;
        case SideLeft:
            m_sideChoice->setItemText(i, tr("Left"));
            break;
        case SideRight:
            m_sideChoice->setItemText(i, tr("Right"));
            break;
        default:
            m_sideChoice->setItemText(i, tr("Neither (left and right side by side)"));
            break;
        }
    }
    fillSidesTable(); // its headers
    fillBarChart();   // its title and legend
    m_curveLabel->setText(tr("Angle:"));
    m_trendLabel->setText(tr("Angle:"));
    m_beforeCurve->setName(tr("Before"));
    m_afterCurve->setName(tr("After"));
    m_trendSeries->setName(tr("Range of motion"));
    m_trendPoints->setName(tr("Sessions"));
    m_trendNormal->setName(tr("Normal range (AAOS)"));
    m_curveNormalMin->setName(tr("Normal range (AAOS)"));
}

void ComparisonPage::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
        reloadSessions();
    }
    QWidget::changeEvent(event);
}

const storage::SessionRecord* ComparisonPage::sessionById(std::int64_t id) const {
    const auto it = std::find_if(m_sessions.begin(), m_sessions.end(),
                                 [id](const storage::SessionRecord& s) { return s.id == id; });
    return it == m_sessions.end() ? nullptr : &*it;
}

QString ComparisonPage::sessionText(const storage::SessionRecord& s) const {
    QString text =
        tr("%1 · %2 · %3")
            .arg(s.startedAtUtc.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm")),
                 sessionKindLabel(s.kind), reporting::ReportText::exerciseName(s.exercise));
    if (s.simulated) {
        text += tr(" (simulated)");
    }
    if (s.status == storage::SessionStatus::Interrupted) {
        text += tr(" (interrupted)");
    }
    return text;
}

std::optional<std::int64_t> ComparisonPage::chosen(const QComboBox* combo) const {
    if (combo->currentIndex() < 0) {
        return std::nullopt;
    }
    return combo->currentData().toLongLong();
}

void ComparisonPage::reloadSessions() {
    const auto previousBefore = chosen(m_beforeCombo);
    const auto previousAfter = chosen(m_afterCombo);
    m_sessions.clear();
    if (const auto patient = m_context.currentPatientId()) {
        auto sessions = m_context.database().sessionsOfPatient(*patient);
        if (!sessions) {
            m_context.showError(tr("The sessions could not be read: %1")
                                    .arg(QString::fromStdString(sessions.error().message)));
        } else {
            m_sessions = std::move(*sessions);
        }
    }
    m_updating = true;
    for (QComboBox* combo : {m_beforeCombo, m_afterCombo}) {
        combo->clear();
        for (const auto& s : m_sessions) {
            combo->addItem(sessionText(s), QVariant::fromValue<qlonglong>(s.id));
            combo->setItemData(combo->count() - 1, sessionText(s), Qt::ToolTipRole);
        }
        // The list opens wide enough to read the titles the closed box elides.
        combo->view()->setMinimumWidth(combo->view()->sizeHintForColumn(0) + 24);
    }
    // Keep the pair on screen if it still exists; otherwise the two newest, older one before.
    const auto select = [](QComboBox* combo, std::optional<std::int64_t> id) {
        const int index = id ? combo->findData(QVariant::fromValue<qlonglong>(*id)) : -1;
        if (index >= 0) {
            combo->setCurrentIndex(index);
        }
        return index >= 0;
    };
    const bool kept = select(m_beforeCombo, previousBefore) && select(m_afterCombo, previousAfter);
    if (!kept && m_sessions.size() >= 2) {
        m_beforeCombo->setCurrentIndex(1);
        m_afterCombo->setCurrentIndex(0);
    }
    m_updating = false;
    m_latestPairButton->setEnabled(m_sessions.size() >= 2);
    refresh();
}

bool ComparisonPage::compare(std::int64_t beforeSessionId, std::int64_t afterSessionId) {
    if (sessionById(beforeSessionId) == nullptr) {
        // Another patient's session: make that patient current first.
        auto session = m_context.database().session(beforeSessionId);
        if (!session) {
            clearResults(tr("The session could not be read: %1")
                             .arg(QString::fromStdString(session.error().message)));
            return false;
        }
        m_context.setCurrentPatient(session->patientId);
        if (sessionById(beforeSessionId) == nullptr) {
            reloadSessions();
        }
    }
    const int before = m_beforeCombo->findData(QVariant::fromValue<qlonglong>(beforeSessionId));
    const int after = m_afterCombo->findData(QVariant::fromValue<qlonglong>(afterSessionId));
    if (before < 0 || after < 0) {
        clearResults(tr("Both sessions must belong to the same patient."));
        return false;
    }
    m_updating = true;
    m_beforeCombo->setCurrentIndex(before);
    m_afterCombo->setCurrentIndex(after);
    m_updating = false;
    refresh();
    return !m_comparison.angles.empty();
}

bool ComparisonPage::isComparable(const storage::SessionRecord& session) {
    if (session.status != storage::SessionStatus::Complete) {
        return false;
    }
    // The measured time: the most frames of any angle at the nominal rate (durationS counts wall
    // time, which a faster-than-real-time source does not share).
    std::int64_t frames = 0;
    for (const storage::AngleSummary& summary : session.summaries) {
        frames = std::max(frames, summary.sampleCount);
    }
    const double measuredS = session.sampleRateHz > 0.0
                                 ? static_cast<double>(frames) / session.sampleRateHz
                                 : session.durationS;
    return frames > 0 && measuredS >= kMinComparableSessionS;
}

bool ComparisonPage::compareLatestPrePostPair() {
    // m_sessions is newest first, so the first of each kind is the latest; interrupted and very
    // short sessions are passed over (they are still in the lists above).
    int skipped = 0;
    const auto latest = [this, &skipped](storage::SessionKind kind) {
        const storage::SessionRecord* found = nullptr;
        for (const storage::SessionRecord& s : m_sessions) {
            if (s.kind != kind) {
                continue;
            }
            if (isComparable(s)) {
                found = &s;
                break;
            }
            ++skipped;
        }
        return found;
    };
    const storage::SessionRecord* pre = latest(storage::SessionKind::PreTreatment);
    const storage::SessionRecord* post = latest(storage::SessionKind::PostTreatment);
    if (pre == nullptr || post == nullptr) {
        QString missing = pre == nullptr && post == nullptr
                              ? tr("This patient has neither a pre-treatment nor a "
                                   "post-treatment session.")
                          : pre == nullptr ? tr("This patient has no pre-treatment session.")
                                           : tr("This patient has no post-treatment session.");
        if (skipped > 0) {
            missing += u' ' + tr("%n interrupted or very short session(s) (under %1 s) left out.",
                                 nullptr, skipped)
                                  .arg(number(kMinComparableSessionS, 0));
        }
        m_status->setText(missing + u' ' +
                          tr("Record one (choose the session kind before recording) or pick two "
                             "sessions above."));
        m_context.showStatus(missing);
        return false;
    }
    const bool compared = compare(pre->id, post->id);
    if (skipped > 0) {
        m_status->setText(
            m_status->text() + u' ' +
            tr("%n interrupted or very short session(s) (under %1 s) left out.", nullptr, skipped)
                .arg(number(kMinComparableSessionS, 0)));
    }
    return compared;
}

void ComparisonPage::clearResults(const QString& why) {
    m_comparison = {};
    m_table->setRowCount(0);
    m_headline->clear();
    m_headline->hide();
    m_showAll->hide();
    m_barSeries->clear();
    removeAxes(m_barChart);
    m_beforeCurve->clear();
    m_afterCurve->clear();
    m_curveNormalMin->clear();
    m_curveNormalMax->clear();
    m_sidesTable->setRowCount(0);
    m_sideAngles.clear();
    m_sidesLabel->clear();
    m_simulated->hide();
    m_status->setText(why);
    {
        const QSignalBlocker blockCurve(m_curveChannel);
        m_curveChannel->clear();
    }
    // The trend belongs to the patient, not to the pair: it stays when there is a patient.
    fillChannelCombos();
    updateTrend();
}

void ComparisonPage::refresh() {
    if (!m_context.currentPatientId()) {
        clearResults(tr("Choose a patient on the Patients page."));
        return;
    }
    if (m_sessions.size() < 2) {
        clearResults(tr("A comparison needs two sessions of this patient; %1 recorded so far.")
                         .arg(m_sessions.size()));
        return;
    }
    const auto before = chosen(m_beforeCombo);
    const auto after = chosen(m_afterCombo);
    if (!before || !after) {
        clearResults(tr("Choose a session before and a session after."));
        return;
    }
    if (*before == *after) {
        clearResults(tr("Choose two different sessions."));
        return;
    }
    auto comparison = m_context.database().compareSessions(*before, *after);
    if (!comparison) {
        clearResults(tr("The sessions could not be compared: %1")
                         .arg(QString::fromStdString(comparison.error().message)));
        return;
    }
    m_comparison = std::move(*comparison);
    const storage::SessionRecord* b = sessionById(*before);
    const storage::SessionRecord* a = sessionById(*after);
    if (m_comparison.byProtocolStep) {
        m_status->setText(tr("Compared by protocol step: %n movement(s), each over its own step "
                             "in each session. Before: %1. After: %2.",
                             nullptr, static_cast<int>(m_comparison.angles.size()))
                              .arg(b != nullptr ? sessionText(*b) : QString::number(*before),
                                   a != nullptr ? sessionText(*a) : QString::number(*after)));
    } else if (m_comparison.angles.empty()) {
        m_status->setText(tr("The two sessions have no angle in common."));
    } else {
        m_status->setText(tr("%1 angles measured in both sessions. Before: %2. After: %3.")
                              .arg(m_comparison.angles.size())
                              .arg(b != nullptr ? sessionText(*b) : QString::number(*before),
                                   a != nullptr ? sessionText(*a) : QString::number(*after)));
        // One session followed a protocol and the other did not: the steps cannot be paired.
        const auto hasProtocol = [this](std::int64_t id) {
            const auto steps = m_context.database().sessionProtocol(id);
            return steps && !steps->empty();
        };
        const bool beforeHas = hasProtocol(*before);
        if (beforeHas != hasProtocol(*after)) {
            m_status->setText(
                m_status->text() + u' ' +
                (beforeHas ? tr("Compared over the whole sessions: the session after was "
                                "recorded without a protocol, so the steps cannot be paired.")
                           : tr("Compared over the whole sessions: the session before was "
                                "recorded without a protocol, so the steps cannot be paired.")));
        }
    }
    const bool beforeSimulated = b != nullptr && b->simulated;
    const bool afterSimulated = a != nullptr && a->simulated;
    if (beforeSimulated || afterSimulated) {
        m_simulated->setText(
            beforeSimulated && afterSimulated
                ? tr("SIMULATED DATA: both sessions come from the simulated sensor suit. These "
                     "numbers are not measurements of the patient.")
            : beforeSimulated
                ? tr("SIMULATED DATA: the session before comes from the simulated sensor suit; "
                     "its numbers are not measurements of the patient.")
                : tr("SIMULATED DATA: the session after comes from the simulated sensor suit; "
                     "its numbers are not measurements of the patient."));
        m_simulated->show();
    } else {
        m_simulated->hide();
    }
    orderAffectedSideFirst();
    fillHeadline();
    fillTable();
    fillBarChart();
    fillSideAngles();
    fillSidesTable();
    fillChannelCombos();
    updateCurves();
    updateTrend();
}

namespace {

/// The side of a channel as the patient record names it; nullopt for the trunk and neck.
std::optional<storage::AffectedSide> sideOf(const QString& channel) {
    const auto side = reporting::sideOfChannel(channel);
    if (!side) {
        return std::nullopt;
    }
    return *side == reporting::BodySide::Left ? storage::AffectedSide::Left
                                              : storage::AffectedSide::Right;
}

/// The angle's range in one session, nullopt where the session did not measure it.
std::optional<double> measuredRangeDeg(const storage::AngleSummary& summary) {
    return summary.sampleCount > 0 ? std::optional<double>(summary.rangeDeg()) : std::nullopt;
}

/// The report's rule (motion::pairedMovement()) for one row.
motion::PairedMovement pairing(const storage::AngleComparison& angle) {
    return motion::pairedMovement(measuredRangeDeg(angle.before), measuredRangeDeg(angle.after));
}

bool moved(const storage::AngleComparison& angle) {
    return pairing(angle) != motion::PairedMovement::HeldStill;
}

/// Moved in one session and stayed still in the other, or (comparing by protocol step) asked for
/// and performed in one session only: a change between the two would compare different
/// exercises.
bool performedOnce(const storage::AngleComparison& angle) {
    return pairing(angle) == motion::PairedMovement::OneSessionOnly;
}

} // namespace

std::optional<QString> ComparisonPage::affectedSideKeyOverride() const {
    switch (m_sideChoice->currentData().toInt()) {
    case SideLeft:
        return storage::affectedSideKey(storage::AffectedSide::Left);
    case SideRight:
        return storage::affectedSideKey(storage::AffectedSide::Right);
    case SideNeither:
        return storage::affectedSideKey(storage::AffectedSide::None);
    default:
        return std::nullopt;
    }
}

std::optional<storage::AffectedSide> ComparisonPage::affectedSide() const {
    switch (m_sideChoice->currentData().toInt()) {
    case SideLeft:
        return storage::AffectedSide::Left;
    case SideRight:
        return storage::AffectedSide::Right;
    case SideNeither:
        return std::nullopt;
    default:
        break;
    }
    const auto patient = m_context.currentPatientId();
    if (!patient) {
        return std::nullopt;
    }
    const auto record = m_context.database().patient(*patient);
    if (!record || (record->affectedSide != storage::AffectedSide::Left &&
                    record->affectedSide != storage::AffectedSide::Right)) {
        return std::nullopt;
    }
    return record->affectedSide;
}

void ComparisonPage::orderAffectedSideFirst() {
    // The affected side's angles that moved first, largest change first; then the other moved
    // angles by change; the unmoved last (folded away in the table).
    const auto side = affectedSide();
    const auto rank = [&](const storage::AngleComparison& a) {
        if (!moved(a)) {
            return 3;
        }
        if (performedOnce(a)) {
            return 2;
        }
        return side && sideOf(a.channel) != side ? 1 : 0;
    };
    std::stable_sort(m_comparison.angles.begin(), m_comparison.angles.end(),
                     [&](const auto& x, const auto& y) {
                         if (rank(x) != rank(y)) {
                             return rank(x) < rank(y);
                         }
                         return std::abs(x.rangeChangeDeg) > std::abs(y.rangeChangeDeg);
                     });
    m_sortColumn = -1;
    m_table->horizontalHeader()->setSortIndicator(-1, Qt::DescendingOrder);
}

void ComparisonPage::fillHeadline() {
    // The report's wording and choice of angles (report_headline.h): the window and the paper
    // say the same; the window shows the three largest changes.
    const auto side = affectedSide();
    std::optional<reporting::BodySide> bodySide;
    if (side) {
        bodySide = *side == storage::AffectedSide::Right ? reporting::BodySide::Right
                                                         : reporting::BodySide::Left;
    }
    std::vector<reporting::HeadlineAngle> angles;
    for (const storage::AngleComparison& angle : m_comparison.angles) {
        reporting::HeadlineAngle h;
        h.channel = angle.channel;
        h.comparison = true;
        h.beforeRangeDeg = measuredRangeDeg(angle.before);
        h.minDeg = angle.after.minDeg;
        h.maxDeg = angle.after.maxDeg;
        if (const auto limits = normalLimitsDeg(angle.channel)) {
            h.normalMinDeg = limits->first;
            h.normalMaxDeg = limits->second;
        }
        angles.push_back(h);
    }
    QStringList lines;
    constexpr int kHeadlineAngles = 3;
    for (const reporting::HeadlineAngle& angle : reporting::headlineAngles(angles, bodySide)) {
        if (lines.size() >= kHeadlineAngles) {
            break;
        }
        const QString other = reporting::otherSideChannel(angle.channel);
        const auto otherSide = std::find_if(angles.begin(), angles.end(),
                                            [&](const auto& a) { return a.channel == other; });
        lines << reporting::headlineLine(angle,
                                         otherSide != angles.end()
                                             ? std::optional(*otherSide)
                                             : std::optional<reporting::HeadlineAngle>(),
                                         bodySide, QLocale());
    }
    if (lines.isEmpty()) {
        m_headline->clear();
        m_headline->hide();
        return;
    }
    const QString title = !side ? tr("Largest changes:")
                          : *side == storage::AffectedSide::Right
                              ? tr("Affected side (right), largest changes first:")
                              : tr("Affected side (left), largest changes first:");
    m_headline->setText(title + u'\n' + lines.join(u'\n'));
    m_headline->show();
}

void ComparisonPage::applyFolding() {
    int hidden = 0;
    for (int row = 0; row < m_table->rowCount(); ++row) {
        const QTableWidgetItem* item = m_table->item(row, AngleColumn);
        const QString channel = item != nullptr ? item->data(Qt::UserRole).toString() : QString();
        const auto it = std::find_if(m_comparison.angles.begin(), m_comparison.angles.end(),
                                     [&](const auto& a) { return a.channel == channel; });
        const bool fold = it != m_comparison.angles.end() && !moved(*it) && !m_showAll->isChecked();
        m_table->setRowHidden(row, fold);
        hidden += (it != m_comparison.angles.end() && !moved(*it)) ? 1 : 0;
    }
    m_showAll->setText(tr("Show all angles (%n did not move)", nullptr, hidden));
    m_showAll->setVisible(hidden > 0);
}

double ComparisonPage::sortKey(const storage::AngleComparison& angle, int column) {
    const auto orLowest = [](std::optional<double> v) {
        return v.value_or(-std::numeric_limits<double>::infinity());
    };
    switch (column) {
    case BeforeRangeColumn:
        return angle.before.rangeDeg();
    case BeforeExtremesColumn:
        return orLowest(angle.before.minDeg);
    case AfterRangeColumn:
        return angle.after.rangeDeg();
    case AfterExtremesColumn:
        return orLowest(angle.after.minDeg);
    case ChangeDegColumn:
        return performedOnce(angle) ? -std::numeric_limits<double>::infinity()
                                    : angle.rangeChangeDeg;
    case ChangePercentColumn:
        return performedOnce(angle) ? -std::numeric_limits<double>::infinity()
                                    : orLowest(angle.rangeChangePercent);
    case NormalRangeColumn: {
        const auto limits = normalLimitsDeg(angle.channel);
        return limits ? limits->second - limits->first : -std::numeric_limits<double>::infinity();
    }
    case BeforeShareColumn:
        return orLowest(shareOfNormal(angle.before));
    case AfterShareColumn:
        return orLowest(shareOfNormal(angle.after));
    default:
        return 0.0;
    }
}

void ComparisonPage::sortBy(int column, Qt::SortOrder order) {
    if (column < 0 || column >= ColumnCount) {
        return;
    }
    const bool descending = order == Qt::DescendingOrder;
    std::stable_sort(
        m_comparison.angles.begin(), m_comparison.angles.end(), [&](const auto& x, const auto& y) {
            if (column == AngleColumn) {
                const int c =
                    QString::localeAwareCompare(channelLabel(x.channel), channelLabel(y.channel));
                return descending ? c > 0 : c < 0;
            }
            const double a = sortKey(x, column);
            const double b = sortKey(y, column);
            return descending ? a > b : a < b;
        });
    m_sortColumn = column;
    m_sortOrder = order;
    m_table->horizontalHeader()->setSortIndicator(column, order);
    fillTable();
}

void ComparisonPage::fillTable() {
    const QSignalBlocker blocker(m_table);
    m_table->setRowCount(static_cast<int>(m_comparison.angles.size()));
    for (int row = 0; row < static_cast<int>(m_comparison.angles.size()); ++row) {
        const storage::AngleComparison& angle = m_comparison.angles[static_cast<std::size_t>(row)];
        auto* name = cell(channelLabel(angle.channel), Qt::AlignLeft);
        name->setData(Qt::UserRole, angle.channel);
        name->setToolTip(angle.channel);
        m_table->setItem(row, AngleColumn, name);
        const bool once = performedOnce(angle);
        const auto rangeText = [&](const storage::AngleSummary& summary) {
            if (summary.sampleCount == 0) {
                return tr("not performed");
            }
            return once && !motion::isMovementRange(summary.rangeDeg())
                       ? tr("not performed (%1°)").arg(number(summary.rangeDeg()))
                       : number(summary.rangeDeg());
        };
        m_table->setItem(row, BeforeRangeColumn, cell(rangeText(angle.before)));
        m_table->setItem(row, BeforeExtremesColumn, cell(extremes(angle.before)));
        m_table->setItem(row, AfterRangeColumn, cell(rangeText(angle.after)));
        m_table->setItem(row, AfterExtremesColumn, cell(extremes(angle.after)));
        auto* change = cell(once ? QStringLiteral("–") : signedNumber(angle.rangeChangeDeg));
        change->setToolTip(
            once ? tr("This movement was performed in one of the two sessions only: the sessions "
                      "are not comparable for this angle.")
                 : tr("Minimum moved by %1°, maximum by %2°.")
                       .arg(signedNumber(angle.minChangeDeg), signedNumber(angle.maxChangeDeg)));
        m_table->setItem(row, ChangeDegColumn, change);
        auto* percent =
            cell(angle.rangeChangePercent && !once ? signedNumber(*angle.rangeChangePercent)
                                                   : QStringLiteral("–"));
        if (once) {
            percent->setToolTip(change->toolTip());
        } else if (!angle.rangeChangePercent) {
            percent->setToolTip(tr("The range before was under %1°: a percentage of it would "
                                   "mostly measure noise. The change in degrees is shown.")
                                    .arg(number(motion::kMinRangeForRelativeChangeDeg, 0)));
        }
        m_table->setItem(row, ChangePercentColumn, percent);
        m_table->setItem(row, NormalRangeColumn, cell(normalRangeText(angle.channel)));
        const auto share = [](const storage::AngleSummary& s) {
            const auto value = shareOfNormal(s);
            return value ? tr("%1 %").arg(number(100.0 * *value, 0)) : QStringLiteral("–");
        };
        m_table->setItem(row, BeforeShareColumn, cell(share(angle.before)));
        m_table->setItem(row, AfterShareColumn, cell(share(angle.after)));
        if (once) {
            // no colour: not a change
        } else if (angle.rangeChangeDeg > 0.05) {
            change->setForeground(QColor(0x1b, 0x7f, 0x3b));
        } else if (angle.rangeChangeDeg < -0.05) {
            change->setForeground(QColor(0xb0, 0x00, 0x20));
        }
    }
    m_table->resizeColumnsToContents();
    m_table->horizontalHeader()->setStretchLastSection(true);
    applyFolding();
}

void ComparisonPage::fillSideAngles() {
    m_sideAngles = m_comparison.angles;
    if (!m_comparison.byProtocolStep) {
        return;
    }
    // A protocol that asks for one side only: the other side during that same step is the
    // reference (the patient may move both, as the simulated patient does).
    storage::Database& database = m_context.database();
    for (const storage::AngleComparison& angle : m_comparison.angles) {
        const QString other = reporting::otherSideChannel(angle.channel);
        if (other.isEmpty() || std::any_of(m_sideAngles.begin(), m_sideAngles.end(),
                                           [&](const auto& a) { return a.channel == other; })) {
            continue;
        }
        const auto during = [&](std::int64_t sessionId,
                                const std::optional<storage::StepWindow>& step) {
            storage::AngleSummary summary;
            summary.channel = other;
            if (step) {
                auto range = database.rangeInWindow(sessionId, other, step->startS, step->endS);
                if (range) {
                    summary = std::move(*range);
                } else {
                    m_context.showStatus(tr("The other side could not be read: %1")
                                             .arg(QString::fromStdString(range.error().message)));
                }
            }
            return summary;
        };
        storage::AngleComparison row;
        row.channel = other;
        row.before = during(m_comparison.beforeSessionId, angle.beforeStep);
        row.after = during(m_comparison.afterSessionId, angle.afterStep);
        row.beforeStep = angle.beforeStep;
        row.afterStep = angle.afterStep;
        m_sideAngles.push_back(std::move(row));
    }
}

QString ComparisonPage::barTitle() const {
    return m_barChart->title();
}

QString ComparisonPage::curveTitle() const {
    return m_curveChart->title();
}

void ComparisonPage::fillSidesTable() {
    const auto side = affectedSide();
    const bool left = side == storage::AffectedSide::Left;
    if (side) {
        m_sidesTable->setHorizontalHeaderLabels(
            {tr("Angle (affected side)"), tr("Affected before (°)"), tr("Unaffected before (°)"),
             tr("Affected after (°)"), tr("Unaffected after, reference (°)"),
             tr("Affected − unaffected after (°)"), tr("Affected of reference after (%)")});
    } else {
        m_sidesTable->setHorizontalHeaderLabels(
            {tr("Angle"), tr("Left before (°)"), tr("Right before (°)"), tr("Left after (°)"),
             tr("Right after (°)"), tr("Left − right after (°)"), tr("Left of right after (%)")});
    }
    std::vector<QString> channels;
    for (const storage::AngleComparison& angle : m_sideAngles) {
        channels.push_back(angle.channel);
    }
    const auto find = [this](const QString& channel) {
        return &*std::find_if(m_sideAngles.begin(), m_sideAngles.end(),
                              [&](const auto& a) { return a.channel == channel; });
    };
    // Only the motions that moved on either side in either session: the rest compares noise.
    std::vector<std::pair<const storage::AngleComparison*, const storage::AngleComparison*>> rows;
    const auto pairs =
        reporting::sidePairs(channels, side ? std::optional(left ? reporting::BodySide::Left
                                                                 : reporting::BodySide::Right)
                                            : std::nullopt);
    for (const reporting::SidePair& pair : pairs) {
        const storage::AngleComparison* first = find(pair.first);
        const storage::AngleComparison* second = find(pair.second);
        if (moved(*first) || moved(*second)) {
            rows.emplace_back(first, second);
        }
    }
    // Largest difference after first: where the affected side lags its reference most.
    std::stable_sort(rows.begin(), rows.end(), [](const auto& x, const auto& y) {
        return std::abs(x.first->after.rangeDeg() - x.second->after.rangeDeg()) >
               std::abs(y.first->after.rangeDeg() - y.second->after.rangeDeg());
    });
    m_sidesTable->setRowCount(static_cast<int>(rows.size()));
    const auto rangeCell = [](const storage::AngleSummary& summary) {
        QTableWidgetItem* item =
            cell(summary.sampleCount == 0 ? tr("not performed") : number(summary.rangeDeg()));
        item->setToolTip(extremes(summary));
        return item;
    };
    for (int row = 0; row < static_cast<int>(rows.size()); ++row) {
        const auto& [first, second] = rows[static_cast<std::size_t>(row)];
        auto* name = cell(channelLabel(first->channel), Qt::AlignLeft);
        name->setData(Qt::UserRole, first->channel);
        m_sidesTable->setItem(row, SideAngleColumn, name);
        m_sidesTable->setItem(row, FirstBeforeColumn, rangeCell(first->before));
        m_sidesTable->setItem(row, SecondBeforeColumn, rangeCell(second->before));
        m_sidesTable->setItem(row, FirstAfterColumn, rangeCell(first->after));
        m_sidesTable->setItem(row, SecondAfterColumn, rangeCell(second->after));
        const bool bothAfter = first->after.sampleCount > 0 && second->after.sampleCount > 0;
        m_sidesTable->setItem(
            row, SideDifferenceColumn,
            cell(bothAfter ? signedNumber(first->after.rangeDeg() - second->after.rangeDeg())
                           : QStringLiteral("–")));
        const auto percent =
            reporting::percentOfReference(first->after.rangeDeg(), second->after.rangeDeg());
        m_sidesTable->setItem(
            row, SidePercentColumn,
            cell(percent && bothAfter ? number(*percent, 0) : QStringLiteral("–")));
    }
    m_sidesTable->resizeColumnsToContents();
    m_sidesTable->horizontalHeader()->setStretchLastSection(true);
    if (m_comparison.angles.empty()) {
        m_sidesLabel->clear();
        return;
    }
    QString text = !side  ? tr("No affected side set: left and right side by side.")
                   : left ? tr("Reference: the unaffected right side.")
                          : tr("Reference: the unaffected left side.");
    text += u' ';
    if (m_comparison.byProtocolStep) {
        text += tr("By protocol step: each side over the step of its movement, or over the "
                   "other side's step when the protocol does not ask for it.");
        text += u' ';
    } else {
        text += tr("Whole sessions (not both recorded with a protocol).");
        text += u' ';
    }
    text += rows.empty() ? tr("No motion was measured and moved on both sides.")
                         : tr("Ranges of motion; motions that moved less than %1° on both sides "
                              "in both sessions are left out.")
                               .arg(number(motion::kMinRangeForRelativeChangeDeg, 0));
    m_sidesLabel->setText(text);
}

void ComparisonPage::fillBarChart() {
    m_barSeries->clear();
    removeAxes(m_barChart);
    auto* before = new QBarSet(tr("Before"));
    before->setColor(kBeforeColor);
    auto* after = new QBarSet(tr("After"));
    after->setColor(kAfterColor);
    auto* normal = new QBarSet(tr("Normal (AAOS)"));
    normal->setColor(kNormalColor);
    // Only the angles that moved: a joint that stayed still in both sessions has nothing to show
    // but its normal range, and 26 groups of bars would leave no room for the names. The table
    // lists every angle. Bottom to top, so that the chart reads in the table's order.
    // By protocol step, every step has its group (each was asked for), named by its number in
    // the session before (after, when only that one performed it).
    m_barCategories.clear();
    double top = 10.0;
    for (auto it = m_comparison.angles.rbegin(); it != m_comparison.angles.rend(); ++it) {
        const storage::AngleComparison& angle = *it;
        if (!m_comparison.byProtocolStep &&
            std::max(angle.before.rangeDeg(), angle.after.rangeDeg()) <
                motion::kMinRangeForRelativeChangeDeg) {
            continue;
        }
        const auto& step = angle.beforeStep ? angle.beforeStep : angle.afterStep;
        m_barCategories
            << (m_comparison.byProtocolStep && step
                    ? tr("Step %1: %2").arg(step->stepIndex + 1).arg(channelLabel(angle.channel))
                    : channelLabel(angle.channel));
        const auto limits = normalLimitsDeg(angle.channel);
        const double normalDeg = limits ? limits->second - limits->first : 0.0;
        before->append(angle.before.rangeDeg());
        after->append(angle.after.rangeDeg());
        normal->append(normalDeg);
        top = std::max({top, angle.before.rangeDeg(), angle.after.rangeDeg(), normalDeg});
    }
    m_barChart->setTitle(
        m_comparison.byProtocolStep
            ? tr("Range of motion per protocol step, each session over its own step (°)")
        : m_barCategories.size() == static_cast<qsizetype>(m_comparison.angles.size())
            ? tr("Range of motion per angle, whole sessions (°)")
            : tr("Range of motion of the angles that moved at least %1°, whole sessions (°)")
                  .arg(number(motion::kMinRangeForRelativeChangeDeg, 0)));
    m_barSeries->append(before);
    m_barSeries->append(after);
    m_barSeries->append(normal);
    auto* categoryAxis = new QBarCategoryAxis;
    categoryAxis->append(m_barCategories);
    auto* valueAxis = new QValueAxis;
    valueAxis->setRange(0.0, std::ceil(top * 1.1 / 10.0) * 10.0);
    // No axis title: the chart's title names the range and its unit, and the height is the
    // groups' (see the legend).
    valueAxis->setLabelFormat(QStringLiteral("%.0f"));
    m_barChart->addAxis(categoryAxis, Qt::AlignLeft);
    m_barChart->addAxis(valueAxis, Qt::AlignBottom);
    m_barSeries->attachAxis(categoryAxis);
    m_barSeries->attachAxis(valueAxis);
}

void ComparisonPage::fillChannelCombos() {
    m_updating = true;
    const QString previousCurve = m_curveChannel->currentData().toString();
    m_curveChannel->clear();
    for (const storage::AngleComparison& angle : m_comparison.angles) {
        m_curveChannel->addItem(channelLabel(angle.channel), angle.channel);
    }
    // Default: the headline's angle (the affected side's largest change), the table's first row.
    int curveIndex = m_curveChannel->findData(previousCurve);
    if (curveIndex < 0 && !m_comparison.angles.empty()) {
        curveIndex = 0;
    }
    m_curveChannel->setCurrentIndex(curveIndex);

    // The trend can show any angle some session of the patient measured.
    const QString previousTrend = m_trendChannel->currentData().toString();
    std::set<QString> channels;
    for (const auto& s : m_sessions) {
        for (const auto& summary : s.summaries) {
            if (summary.sampleCount > 0) {
                channels.insert(summary.channel);
            }
        }
    }
    m_trendChannel->clear();
    for (const QString& channel : channels) {
        m_trendChannel->addItem(channelLabel(channel), channel);
    }
    // The headline's angle first, as the curves; else what was shown before.
    int trendIndex = m_trendChannel->findData(m_curveChannel->currentData());
    if (trendIndex < 0) {
        trendIndex = m_trendChannel->findData(previousTrend);
    }
    if (trendIndex < 0 && m_trendChannel->count() > 0) {
        trendIndex = 0;
    }
    m_trendChannel->setCurrentIndex(trendIndex);
    m_updating = false;
}

void ComparisonPage::updateCurves() {
    m_beforeCurve->clear();
    m_afterCurve->clear();
    m_curveNormalMin->clear();
    m_curveNormalMax->clear();
    removeAxes(m_curveChart);
    const QString channel = m_curveChannel->currentData().toString();
    if (channel.isEmpty() || m_comparison.angles.empty()) {
        m_curveChart->setTitle(tr("No angle to draw"));
        return;
    }
    storage::Database& database = m_context.database();
    const auto row = std::find_if(m_comparison.angles.begin(), m_comparison.angles.end(),
                                  [&](const auto& a) { return a.channel == channel; });
    // By protocol step: each session's curve is its step of the movement (none where that session
    // did not perform it), on the step's own clock, so that the two repetitions lie one over the
    // other; without protocols, the whole sessions.
    const auto seriesOf =
        [&](std::int64_t sessionId,
            const std::optional<storage::StepWindow>& step) -> Result<storage::AngleSeries> {
        if (!m_comparison.byProtocolStep) {
            return database.angleSeries(sessionId, channel);
        }
        if (!step) {
            return storage::AngleSeries{channel, {}, {}};
        }
        return database.angleSeriesInWindow(sessionId, channel, step->startS, step->endS);
    };
    const bool hasRow = row != m_comparison.angles.end();
    auto beforeSeries = seriesOf(m_comparison.beforeSessionId,
                                 hasRow ? row->beforeStep : std::optional<storage::StepWindow>());
    auto afterSeries = seriesOf(m_comparison.afterSessionId,
                                hasRow ? row->afterStep : std::optional<storage::StepWindow>());
    if (!beforeSeries || !afterSeries) {
        const auto& error = !beforeSeries ? beforeSeries.error() : afterSeries.error();
        m_curveChart->setTitle(
            tr("The curves could not be read: %1").arg(QString::fromStdString(error.message)));
        return;
    }
    setSeriesPoints(m_beforeCurve, *beforeSeries);
    setSeriesPoints(m_afterCurve, *afterSeries);
    if (beforeSeries->timeS.empty() && afterSeries->timeS.empty()) {
        m_curveChart->setTitle(
            tr("%1: these sessions stored no curve, only their ranges").arg(channelLabel(channel)));
        return;
    }
    if (!m_comparison.byProtocolStep) {
        m_curveChart->setTitle(
            tr("%1, whole sessions (time from each session's start; not both recorded with a "
               "protocol)")
                .arg(channelLabel(channel)));
    } else if (beforeSeries->timeS.empty() || afterSeries->timeS.empty()) {
        m_curveChart->setTitle(
            (beforeSeries->timeS.empty()
                 ? tr("%1, its protocol step (time from the step's start); not performed before")
                 : tr("%1, its protocol step (time from the step's start); not performed after"))
                .arg(channelLabel(channel)));
    } else {
        m_curveChart->setTitle(
            tr("%1, protocol step %2 before and step %3 after (time from the step's start)")
                .arg(channelLabel(channel))
                .arg(row->beforeStep->stepIndex + 1)
                .arg(row->afterStep->stepIndex + 1));
    }
    double lastS = 1.0;
    double lowDeg = 0.0;
    double highDeg = 10.0;
    for (const QLineSeries* series : {m_beforeCurve, m_afterCurve}) {
        for (const QPointF& p : series->points()) {
            lastS = std::max(lastS, p.x());
            lowDeg = std::min(lowDeg, p.y());
            highDeg = std::max(highDeg, p.y());
        }
    }
    // The published bounds of both directions, each drawn where it exists.
    if (const auto channelId = channelOf(channel)) {
        const motion::AngleLimit& normal = motion::normativeRange(*channelId).normal;
        for (const auto& [rad, line] : {std::pair{normal.minRad, m_curveNormalMin},
                                        std::pair{normal.maxRad, m_curveNormalMax}}) {
            if (std::isfinite(rad)) {
                const double deg = motion::radToDeg(rad);
                line->replace(QList<QPointF>{{0.0, deg}, {lastS, deg}});
                lowDeg = std::min(lowDeg, deg);
                highDeg = std::max(highDeg, deg);
            }
        }
    }
    auto* timeAxis = new QValueAxis;
    timeAxis->setRange(0.0, lastS);
    timeAxis->setTitleText(tr("Time (s)"));
    auto* angleAxis = new QValueAxis;
    const double marginDeg = 0.05 * (highDeg - lowDeg) + 1.0;
    angleAxis->setRange(lowDeg - marginDeg, highDeg + marginDeg);
    angleAxis->setTitleText(tr("Angle (°)"));
    angleAxis->setLabelFormat(QStringLiteral("%.0f"));
    timeAxis->setLabelFormat(QStringLiteral("%.0f"));
    m_curveChart->addAxis(timeAxis, Qt::AlignBottom);
    m_curveChart->addAxis(angleAxis, Qt::AlignLeft);
    for (QLineSeries* series : {m_beforeCurve, m_afterCurve, m_curveNormalMin, m_curveNormalMax}) {
        series->attachAxis(timeAxis);
        series->attachAxis(angleAxis);
    }
}

void ComparisonPage::updateTrend() {
    m_trendSeries->clear();
    m_trendPoints->clear();
    m_trendNormal->clear();
    removeAxes(m_trendChart);
    const auto patient = m_context.currentPatientId();
    const QString channel = m_trendChannel->currentData().toString();
    if (!patient || channel.isEmpty()) {
        m_trendChart->setTitle(tr("No angle to draw"));
        return;
    }
    auto trend = m_context.database().angleTrend(*patient, channel);
    if (!trend) {
        m_trendChart->setTitle(tr("The trend could not be read: %1")
                                   .arg(QString::fromStdString(trend.error().message)));
        return;
    }
    m_trendChart->setTitle(tr("%1: range of motion per session").arg(channelLabel(channel)));
    QList<QPointF> points;
    double highDeg = 10.0;
    for (const storage::TrendPoint& point : *trend) {
        points.append(QPointF(static_cast<double>(point.startedAtUtc.toMSecsSinceEpoch()),
                              point.summary.rangeDeg()));
        highDeg = std::max(highDeg, point.summary.rangeDeg());
    }
    m_trendSeries->replace(points);
    m_trendPoints->replace(points);
    if (points.isEmpty()) {
        return;
    }
    // A single session still gets an axis some hours wide around it.
    constexpr double kHalfDayMs = 12.0 * 3600.0 * 1000.0;
    double firstMs = points.front().x();
    double lastMs = points.back().x();
    const double padMs = std::max(kHalfDayMs / 12.0, 0.05 * (lastMs - firstMs));
    firstMs -= padMs;
    lastMs += padMs;
    if (const auto limits = normalLimitsDeg(channel)) {
        const double normalDeg = limits->second - limits->first;
        m_trendNormal->append(firstMs, normalDeg);
        m_trendNormal->append(lastMs, normalDeg);
        highDeg = std::max(highDeg, normalDeg);
    }
    auto* dateAxis = new QDateTimeAxis;
    dateAxis->setRange(QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(firstMs)),
                       QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(lastMs)));
    // Sessions of one day or two would all be labelled with the same date: show the time too.
    constexpr double kThreeDaysMs = 3.0 * 24.0 * 3600.0 * 1000.0;
    dateAxis->setFormat(lastMs - firstMs < kThreeDaysMs ? QStringLiteral("yyyy-MM-dd HH:mm")
                                                        : QStringLiteral("yyyy-MM-dd"));
    dateAxis->setTitleText(tr("Session date"));
    auto* valueAxis = new QValueAxis;
    valueAxis->setRange(0.0, std::ceil(highDeg * 1.1 / 10.0) * 10.0);
    // Short: the title runs along the trend's plot, which is low at 1280x800.
    valueAxis->setTitleText(tr("Range (°)"));
    valueAxis->setLabelFormat(QStringLiteral("%.0f"));
    m_trendChart->addAxis(dateAxis, Qt::AlignBottom);
    m_trendChart->addAxis(valueAxis, Qt::AlignLeft);
    for (QXYSeries* series :
         {static_cast<QXYSeries*>(m_trendSeries), static_cast<QXYSeries*>(m_trendPoints),
          static_cast<QXYSeries*>(m_trendNormal)}) {
        series->attachAxis(dateAxis);
        series->attachAxis(valueAxis);
    }
}

} // namespace rehab::ui
