// The recording protocol on the Capture page (see the header).
#include "rehab/ui/protocol_panel.h"

#include "rehab/ui/angle_chart.h"

#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QToolButton>
#include <QVBoxLayout>

namespace rehab::ui {
namespace {

constexpr int kChannelRole = Qt::UserRole;

QString keyOf(motion::AngleChannel channel) {
    const auto name = motion::angleChannelInfo(channel).name;
    return QString::fromLatin1(name.data(), static_cast<qsizetype>(name.size()));
}

} // namespace

QString protocolPresetLabel(motion::ProtocolPreset preset) {
    switch (preset) {
    case motion::ProtocolPreset::UpperLimbRight:
        return ProtocolPanel::tr("Upper limb, right");
    case motion::ProtocolPreset::UpperLimbLeft:
        return ProtocolPanel::tr("Upper limb, left");
    case motion::ProtocolPreset::LowerLimbRight:
        return ProtocolPanel::tr("Lower limb, right");
    case motion::ProtocolPreset::LowerLimbLeft:
        return ProtocolPanel::tr("Lower limb, left");
    }
    return {};
}

QString protocolInstruction(motion::AngleChannel channel) {
    using motion::AngleChannel;
    switch (channel) {
    case AngleChannel::ShoulderRFlexion:
    case AngleChannel::ShoulderLFlexion:
        return ProtocolPanel::tr("raise the straight arm forwards and up as far as you can, then "
                                 "lower it");
    case AngleChannel::ShoulderRAbduction:
    case AngleChannel::ShoulderLAbduction:
        return ProtocolPanel::tr("raise the straight arm sideways and up as far as you can, then "
                                 "lower it");
    case AngleChannel::ElbowRFlexion:
    case AngleChannel::ElbowLFlexion:
        return ProtocolPanel::tr("bend and straighten the elbow as far as you can");
    case AngleChannel::HipRFlexion:
    case AngleChannel::HipLFlexion:
        return ProtocolPanel::tr("squat down as far as is comfortable and stand up again");
    case AngleChannel::KneeRFlexion:
    case AngleChannel::KneeLFlexion:
        return ProtocolPanel::tr("standing, bend the knee to bring the heel towards the buttock, "
                                 "then straighten it");
    default:
        return ProtocolPanel::tr("move the joint through its whole range");
    }
}

ProtocolPanel::ProtocolPanel(QWidget* parent)
    : QWidget(parent) {
    setObjectName(QStringLiteral("protocolPanel"));
    m_title = new QLabel(this);
    m_presetCombo = new QComboBox(this);
    m_presetCombo->setObjectName(QStringLiteral("protocolPresetCombo"));
    // As narrow as a short preset name: the row it sits in is shared (German names are long).
    m_presetCombo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_presetCombo->setMinimumContentsLength(14);
    m_presetCombo->addItem(QString(), -1);
    for (const motion::ProtocolPreset preset : motion::allProtocolPresets()) {
        m_presetCombo->addItem(protocolPresetLabel(preset), static_cast<int>(preset));
    }
    connect(m_presetCombo, &QComboBox::activated, this, [this](int index) {
        const int preset = m_presetCombo->itemData(index).toInt();
        if (preset >= 0) {
            applyPreset(static_cast<motion::ProtocolPreset>(preset));
        }
    });

    m_list = new QListWidget(this);
    m_list->setObjectName(QStringLiteral("protocolMovementList"));
    m_list->setMaximumHeight(100);
    for (const motion::ProtocolMovement& movement : motion::protocolMovements()) {
        auto* item = new QListWidgetItem(angleChannelLabel(movement.channel), m_list);
        item->setData(kChannelRole, static_cast<int>(movement.channel));
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable);
        item->setCheckState(Qt::Unchecked);
    }
    connect(m_list, &QListWidget::itemChanged, this, [this] {
        if (!m_updating) {
            m_presetCombo->setCurrentIndex(0);
            refreshPrompt();
            Q_EMIT protocolEdited();
        }
    });

    m_editButton = new QToolButton(this);
    m_editButton->setObjectName(QStringLiteral("protocolEditButton"));
    m_editButton->setCheckable(true);
    m_editButton->setToolButtonStyle(Qt::ToolButtonTextOnly);
    connect(m_editButton, &QToolButton::toggled, this, [this] { refreshPrompt(); });

    m_upButton = new QToolButton(this);
    m_upButton->setObjectName(QStringLiteral("protocolUpButton"));
    m_upButton->setArrowType(Qt::UpArrow);
    connect(m_upButton, &QToolButton::clicked, this, [this] { moveCurrent(-1); });
    m_downButton = new QToolButton(this);
    m_downButton->setObjectName(QStringLiteral("protocolDownButton"));
    m_downButton->setArrowType(Qt::DownArrow);
    connect(m_downButton, &QToolButton::clicked, this, [this] { moveCurrent(1); });

    m_prompt = new QLabel(this);
    m_prompt->setObjectName(QStringLiteral("protocolPromptLabel"));
    m_prompt->setWordWrap(true);
    m_previousButton = new QPushButton(this);
    m_previousButton->setObjectName(QStringLiteral("protocolPreviousButton"));
    connect(m_previousButton, &QPushButton::clicked, this, &ProtocolPanel::previousStepRequested);
    m_nextButton = new QPushButton(this);
    m_nextButton->setObjectName(QStringLiteral("protocolNextButton"));
    connect(m_nextButton, &QPushButton::clicked, this, &ProtocolPanel::nextStepRequested);

    // The choice is a row of its own widget, which the owner places (the Capture page: beside
    // Record); the list (folded away until Edit) and the prompt are the panel's body.
    m_header = new QWidget(this);
    auto* header = new QHBoxLayout(m_header);
    header->setContentsMargins(0, 0, 0, 0);
    header->addWidget(m_title);
    header->addWidget(m_presetCombo, 1);
    header->addWidget(m_editButton);
    auto* arrows = new QVBoxLayout;
    arrows->addWidget(m_upButton);
    arrows->addWidget(m_downButton);
    arrows->addStretch(1);
    auto* editor = new QHBoxLayout;
    editor->addWidget(m_list, 1);
    editor->addLayout(arrows);
    auto* steps = new QHBoxLayout;
    steps->addWidget(m_prompt, 1);
    steps->addWidget(m_previousButton);
    steps->addWidget(m_nextButton);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(editor);
    layout->addLayout(steps);
    retranslate();
    showEditing();
}

std::vector<motion::ProtocolMovement> ProtocolPanel::protocol() const {
    std::vector<motion::ProtocolMovement> movements;
    for (int row = 0; row < m_list->count(); ++row) {
        const QListWidgetItem* item = m_list->item(row);
        if (item->checkState() == Qt::Checked) {
            if (const auto movement = motion::protocolMovement(
                    static_cast<motion::AngleChannel>(item->data(kChannelRole).toInt()))) {
                movements.push_back(*movement);
            }
        }
    }
    return movements;
}

QStringList ProtocolPanel::protocolKeys() const {
    QStringList keys;
    for (const motion::ProtocolMovement& movement : protocol()) {
        keys << keyOf(movement.channel);
    }
    return keys;
}

void ProtocolPanel::setProtocolKeys(const QStringList& keys) {
    m_updating = true;
    for (int row = 0; row < m_list->count(); ++row) {
        m_list->item(row)->setCheckState(Qt::Unchecked);
    }
    int placed = 0;
    for (const QString& key : keys) {
        const QByteArray utf8 = key.toUtf8();
        const auto movement =
            motion::protocolMovementFromKey(std::string_view(utf8.constData(), utf8.size()));
        if (!movement) {
            continue;
        }
        for (int row = placed; row < m_list->count(); ++row) {
            if (m_list->item(row)->data(kChannelRole).toInt() ==
                static_cast<int>(movement->channel)) {
                QListWidgetItem* item = m_list->takeItem(row);
                item->setCheckState(Qt::Checked);
                m_list->insertItem(placed++, item);
                break;
            }
        }
    }
    m_updating = false;
    refreshPrompt();
}

void ProtocolPanel::applyPreset(motion::ProtocolPreset preset) {
    QStringList keys;
    for (const motion::ProtocolMovement& movement : motion::protocolPresetMovements(preset)) {
        keys << keyOf(movement.channel);
    }
    setProtocolKeys(keys);
    m_presetCombo->setCurrentIndex(m_presetCombo->findData(static_cast<int>(preset)));
    Q_EMIT protocolEdited();
}

void ProtocolPanel::moveCurrent(int by) {
    const int row = m_list->currentRow();
    const int to = row + by;
    if (row < 0 || to < 0 || to >= m_list->count()) {
        return;
    }
    m_updating = true;
    QListWidgetItem* item = m_list->takeItem(row);
    m_list->insertItem(to, item);
    m_list->setCurrentRow(to);
    m_updating = false;
    if (item->checkState() == Qt::Checked) {
        m_presetCombo->setCurrentIndex(0);
        refreshPrompt();
        Q_EMIT protocolEdited();
    }
}

void ProtocolPanel::showStep(int index) {
    m_recording = true;
    m_step = index;
    refreshPrompt();
}

void ProtocolPanel::showEditing() {
    m_recording = false;
    m_step = 0;
    refreshPrompt();
}

void ProtocolPanel::refreshPrompt() {
    const std::vector<motion::ProtocolMovement> movements = protocol();
    const int count = static_cast<int>(movements.size());
    const bool editing = !m_recording && m_editButton->isChecked();
    m_presetCombo->setEnabled(!m_recording);
    m_editButton->setEnabled(!m_recording);
    m_list->setVisible(editing);
    m_upButton->setVisible(editing);
    m_downButton->setVisible(editing);
    // Without a protocol the page keeps the room for its curves: no line at all (the panel's
    // body hides; the header is the owner's), unless the list is open.
    setVisible(count > 0 || editing);
    m_previousButton->setVisible(m_recording && count > 0);
    m_nextButton->setVisible(m_recording && count > 0);
    m_previousButton->setEnabled(m_step > 0);
    m_nextButton->setEnabled(m_step < count);
    QFont font = m_prompt->font();
    font.setBold(m_recording && count > 0);
    m_prompt->setFont(font);
    if (!m_recording) {
        QStringList names;
        for (const motion::ProtocolMovement& movement : movements) {
            names << angleChannelLabel(movement.channel);
        }
        m_prompt->setText(count == 0
                              ? tr("No protocol: the recording asks for no particular movement.")
                              : tr("Record will ask for, in this order: %1.")
                                    .arg(names.join(QStringLiteral(", "))));
    } else if (count == 0) {
        m_prompt->clear();
    } else if (m_step >= count) {
        m_prompt->setText(tr("All %n step(s) done: Stop saves the session.", nullptr, count));
    } else {
        const motion::AngleChannel channel = movements[static_cast<std::size_t>(m_step)].channel;
        m_prompt->setText(tr("Step %1 of %2: %3 — %4")
                              .arg(m_step + 1)
                              .arg(count)
                              .arg(angleChannelLabel(channel), protocolInstruction(channel)));
    }
}

void ProtocolPanel::retranslate() {
    m_title->setText(tr("Protocol:"));
    m_editButton->setText(tr("Edit"));
    m_editButton->setToolTip(tr("Tick, untick and reorder the movements of the protocol"));
    m_presetCombo->setItemText(0, tr("Preset..."));
    for (int i = 1; i < m_presetCombo->count(); ++i) {
        m_presetCombo->setItemText(i, protocolPresetLabel(static_cast<motion::ProtocolPreset>(
                                          m_presetCombo->itemData(i).toInt())));
    }
    m_presetCombo->setToolTip(tr("Start from a ready-made list of movements, then tick, untick "
                                 "and reorder"));
    m_list->setToolTip(tr("The movements the recording asks for, in this order (ticked ones "
                          "only). Two sessions recorded with the same protocol are compared "
                          "movement by movement."));
    for (int row = 0; row < m_list->count(); ++row) {
        QListWidgetItem* item = m_list->item(row);
        item->setText(
            angleChannelLabel(static_cast<motion::AngleChannel>(item->data(kChannelRole).toInt())));
    }
    m_upButton->setToolTip(tr("Move the selected movement up"));
    m_downButton->setToolTip(tr("Move the selected movement down"));
    m_previousButton->setText(tr("Previous step"));
    m_previousButton->setToolTip(tr("Go back and perform the previous movement again"));
    m_nextButton->setText(tr("Next step"));
    m_nextButton->setToolTip(tr("This movement is done: ask for the next one"));
    refreshPrompt();
}

void ProtocolPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

} // namespace rehab::ui
