// The Compare page's headline, its table of angles (sorting, folding) and its left/right table.
#include "comparison_support.h"
#include "rehab/session/user_message.h"

namespace rehab::ui {

using namespace comparison;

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
        h.minDeg = angle.after.minDeg();
        h.maxDeg = angle.after.maxDeg();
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
        return orLowest(angle.before.minDeg());
    case AfterRangeColumn:
        return angle.after.rangeDeg();
    case AfterExtremesColumn:
        return orLowest(angle.after.minDeg());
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
        return orLowest(angle.before.shareOfNormalRange());
    case AfterShareColumn:
        return orLowest(angle.after.shareOfNormalRange());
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
            const auto value = s.shareOfNormalRange();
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
    const session::ComparisonQueries queries = m_context.comparisons();
    for (const storage::AngleComparison& angle : m_comparison.angles) {
        const QString other = reporting::otherSideChannel(angle.channel);
        if (other.isEmpty() || std::any_of(m_sideAngles.begin(), m_sideAngles.end(),
                                           [&](const auto& a) { return a.channel == other; })) {
            continue;
        }
        const auto during = [&](std::int64_t sessionId,
                                const std::optional<storage::StepWindow>& step) {
            storage::AngleSummary summary = storage::AngleSummary::named(other.toStdString());
            if (step) {
                auto range = queries.rangeInWindow(sessionId, other, step->startS, step->endS);
                if (range) {
                    summary = std::move(*range);
                } else {
                    m_context.showStatus(tr("The other side could not be read: %1")
                                             .arg(session::userMessage(range.error())));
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

} // namespace rehab::ui
