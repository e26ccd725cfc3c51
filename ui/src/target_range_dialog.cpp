// The dialog that sets a patient's own target range of an angle.
#include "rehab/ui/target_range_dialog.h"

#include "rehab/motion/normative_ranges.h"
#include "rehab/motion/units.h"
#include "rehab/session/user_message.h"
#include "rehab/ui/angle_chart.h"
#include "rehab/ui/workstation_context.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>
#include <cmath>

namespace rehab::ui {
namespace {

// Wide enough for any number a clinician might type, right or wrong: the core, not the spin box,
// decides what a joint can do, and says so.
constexpr double kSpinLimitDeg = 360.0;

QString boundText(double rad) {
    return std::isfinite(rad) ? QString::number(motion::radToDeg(rad), 'f', 0)
                              : QStringLiteral("\u2013");
}

} // namespace

TargetRangeDialog::TargetRangeDialog(WorkstationContext& context, motion::AngleChannel channel,
                                     QWidget* parent)
    : QDialog(parent)
    , m_context(context) {
    setObjectName(QStringLiteral("targetRangeDialog"));
    setWindowTitle(tr("Patient's target ranges"));
    m_angle = new QComboBox(this);
    m_angle->setObjectName(QStringLiteral("targetAngleCombo"));
    for (const auto& info : motion::angleChannelTable()) {
        m_angle->addItem(angleChannelLabel(info.channel), static_cast<int>(info.channel));
    }
    m_angle->setCurrentIndex(m_angle->findData(static_cast<int>(channel)));
    m_min = new QDoubleSpinBox(this);
    m_min->setObjectName(QStringLiteral("targetMinSpin"));
    m_max = new QDoubleSpinBox(this);
    m_max->setObjectName(QStringLiteral("targetMaxSpin"));
    for (QDoubleSpinBox* spin : {m_min, m_max}) {
        spin->setRange(-kSpinLimitDeg, kSpinLimitDeg);
        spin->setDecimals(0);
        spin->setSuffix(QStringLiteral("\u00b0"));
    }
    m_range = new QLabel(this);
    m_range->setObjectName(QStringLiteral("targetRangeLabel"));
    m_range->setWordWrap(true);
    m_message = new QLabel(this);
    m_message->setObjectName(QStringLiteral("targetRangeMessage"));
    m_message->setWordWrap(true);
    m_set = new QPushButton(tr("Set target"), this);
    m_set->setObjectName(QStringLiteral("setTargetButton"));
    m_clear = new QPushButton(tr("Use the normal range"), this);
    m_clear->setObjectName(QStringLiteral("clearTargetButton"));
    auto* close = new QDialogButtonBox(QDialogButtonBox::Close, this);

    auto* form = new QFormLayout;
    form->addRow(tr("Angle:"), m_angle);
    form->addRow(tr("Target minimum:"), m_min);
    form->addRow(tr("Target maximum:"), m_max);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_set);
    buttons->addWidget(m_clear);
    buttons->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    auto* intro = new QLabel(tr("A target replaces the published normal range of this angle for "
                                "this patient: the curves shade it and the range bars warn "
                                "outside it. Negative values are the opposite direction "
                                "(extension, adduction, external rotation, ...)."),
                             this);
    intro->setWordWrap(true);
    layout->addWidget(intro);
    layout->addLayout(form);
    layout->addWidget(m_range);
    layout->addLayout(buttons);
    layout->addWidget(m_message);
    layout->addWidget(close);

    connect(m_angle, &QComboBox::currentIndexChanged, this, [this] {
        m_message->clear();
        showChannel();
    });
    connect(m_set, &QPushButton::clicked, this, &TargetRangeDialog::applyTarget);
    connect(m_clear, &QPushButton::clicked, this, &TargetRangeDialog::clearTarget);
    connect(close, &QDialogButtonBox::rejected, this, &QDialog::reject);
    showChannel();
}

motion::AngleChannel TargetRangeDialog::channel() const {
    return static_cast<motion::AngleChannel>(m_angle->currentData().toInt());
}

void TargetRangeDialog::showChannel() {
    const motion::AngleChannel c = channel();
    const motion::AngleLimit& normal = motion::normativeRange(c).normal;
    const auto target = m_context.targetRanges().target(c);
    // Start from what applies now, so that a small change is a small edit.
    const motion::AngleLimit shown = target ? *target : normal;
    m_min->setValue(std::isfinite(shown.minRad) ? motion::radToDeg(shown.minRad) : 0.0);
    m_max->setValue(std::isfinite(shown.maxRad) ? motion::radToDeg(shown.maxRad) : 0.0);
    QString text = tr("Normal range, AAOS: %1° to %2°.")
                       .arg(boundText(normal.minRad), boundText(normal.maxRad));
    text += u' ';
    text += target ? tr("This patient's target: %1° to %2°.")
                         .arg(boundText(target->minRad), boundText(target->maxRad))
                   : tr("No target set: the normal range applies.");
    m_range->setText(text);
    m_clear->setEnabled(target.has_value());
}

void TargetRangeDialog::applyTarget() {
    const auto set = m_context.setTargetRange(channel(), m_min->value(), m_max->value());
    if (!set) {
        m_message->setText(tr("Not set: %1").arg(session::userMessage(set.error())));
        return;
    }
    m_message->setText(tr("Target set for %1.").arg(angleChannelLabel(channel())));
    showChannel();
}

void TargetRangeDialog::clearTarget() {
    const auto cleared = m_context.clearTargetRange(channel());
    m_message->setText(cleared
                           ? tr("%1 uses the normal range again.").arg(angleChannelLabel(channel()))
                           : tr("Not changed: %1").arg(session::userMessage(cleared.error())));
    showChannel();
}

} // namespace rehab::ui
