// The Compare page: its layout, the session choosers and the comparison they ask for (the
// headline and tables in comparison_table.cpp, the charts in comparison_charts.cpp).
#include "comparison_support.h"
#include "rehab/session/user_message.h"

namespace rehab::ui {

using namespace comparison;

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
    m_barSeries->setObjectName(QStringLiteral("comparisonBarSeries"));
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
    m_beforeCurve->setObjectName(QStringLiteral("beforeCurve"));
    m_beforeCurve->setPen(QPen(kBeforeColor, 2));
    m_afterCurve = new QLineSeries;
    m_afterCurve->setObjectName(QStringLiteral("afterCurve"));
    m_afterCurve->setPen(QPen(kAfterColor, 2));
    m_curveChart = new QChart;
    m_curveNormalMin = new QLineSeries;
    m_curveNormalMin->setObjectName(QStringLiteral("curveNormalMin"));
    m_curveNormalMax = new QLineSeries;
    m_curveNormalMax->setObjectName(QStringLiteral("curveNormalMax"));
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
    m_trendSeries->setObjectName(QStringLiteral("trendSeries"));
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
        auto sessions = m_context.comparisons().sessionsOf(*patient);
        if (!sessions) {
            m_context.showError(tr("The sessions could not be read: %1")
                                    .arg(session::userMessage(sessions.error())));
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
        auto session = m_context.patients().session(beforeSessionId);
        if (!session) {
            clearResults(
                tr("The session could not be read: %1").arg(session::userMessage(session.error())));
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
    // A curve still being read belongs to the pair that is gone.
    m_curveShownGeneration = ++m_curveGeneration;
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
    Q_EMIT comparisonChanged();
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
    auto comparison = m_context.comparisons().compare(*before, *after);
    if (!comparison) {
        clearResults(tr("The sessions could not be compared: %1")
                         .arg(session::userMessage(comparison.error())));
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
            const auto steps = m_context.comparisons().protocol(id);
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
    Q_EMIT comparisonChanged();
}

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
    const auto record = m_context.patients().patient(*patient);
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

} // namespace rehab::ui
