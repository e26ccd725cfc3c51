// The Sensors page: node list, body figure, presets, identify, apply and remember.
#include "rehab/ui/sensor_setup_page.h"

#include "rehab/session/source_types.h"
#include "rehab/session/user_message.h"
#include "rehab/ui/body_figure.h"
#include "rehab/ui/calibration_wizard.h"
#include "rehab/ui/node_status_model.h"

#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>

namespace rehab::ui {

using motion::Segment;

namespace {

// The presets' names for the user (core's English names, marked here for translation).
const char* const kPresetNames[] = {
    QT_TRANSLATE_NOOP("rehab::ui::SensorSetupPage", "Full body (15 nodes)"),
    QT_TRANSLATE_NOOP("rehab::ui::SensorSetupPage", "Right arm"),
    QT_TRANSLATE_NOOP("rehab::ui::SensorSetupPage", "Left leg"),
    QT_TRANSLATE_NOOP("rehab::ui::SensorSetupPage", "Both legs"),
};

constexpr int kIdentifySeconds = 5;

} // namespace

SensorSetupPage::SensorSetupPage(WorkstationContext& context, QWidget* parent)
    : QWidget(parent)
    , m_context(context) {
    setObjectName(QStringLiteral("sensorSetupPage"));
    session::SessionController& controller = m_context.controller();
    m_draft = controller.nodeSetup();

    m_model = new NodeStatusModel(
        controller.source(), m_context.calibrations(),
        [&controller](const session::NodeDescriptor& node) {
            return session::SessionController::nodeKeyOf(controller.source(), node.nodeId);
        },
        this);
    m_model->setObjectName(QStringLiteral("sensorSetupModel"));
    // "Last calibrated": the stored sensor calibrations and this run's posture calibration, new
    // as soon as the wizard (or the magnetometer dialog) calibrates a node.
    m_model->followCalibrationsOf(controller);
    m_table = new QTableView(this);
    m_table->setObjectName(QStringLiteral("sensorTable"));
    m_table->setModel(m_model);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setStretchLastSection(true);

    m_figure = new BodyFigure(this);
    m_hintLabel = new QLabel(this);
    m_hintLabel->setWordWrap(true);

    m_presetLabel = new QLabel(this);
    m_presetCombo = new QComboBox(this);
    m_presetCombo->setObjectName(QStringLiteral("presetCombo"));
    for (const auto& info : session::nodeSetupPresets()) {
        m_presetCombo->addItem(QString(), static_cast<int>(info.preset));
    }
    m_presetButton = new QPushButton(this);
    m_presetButton->setObjectName(QStringLiteral("presetButton"));
    m_identifyButton = new QPushButton(this);
    m_identifyButton->setObjectName(QStringLiteral("identifyButton"));
    m_applyButton = new QPushButton(this);
    m_applyButton->setObjectName(QStringLiteral("applySetupButton"));
    m_calibrateButton = new QPushButton(this);
    m_calibrateButton->setObjectName(QStringLiteral("calibrateButton"));
    m_statusLabel = new QLabel(this);
    m_statusLabel->setObjectName(QStringLiteral("setupStatusLabel"));
    m_statusLabel->setWordWrap(true);
    m_identifyLabel = new QLabel(this);
    m_identifyLabel->setObjectName(QStringLiteral("identifyLabel"));

    auto* presetRow = new QHBoxLayout;
    presetRow->addWidget(m_presetLabel);
    presetRow->addWidget(m_presetCombo, 1);
    presetRow->addWidget(m_presetButton);
    auto* buttonRow = new QHBoxLayout;
    buttonRow->addWidget(m_identifyButton);
    buttonRow->addStretch(1);
    buttonRow->addWidget(m_applyButton);
    buttonRow->addWidget(m_calibrateButton);
    auto* left = new QVBoxLayout;
    left->addLayout(presetRow);
    left->addWidget(m_table, 1);
    left->addWidget(m_identifyLabel);
    left->addLayout(buttonRow);
    left->addWidget(m_statusLabel);
    auto* right = new QVBoxLayout;
    right->addWidget(m_figure, 1);
    right->addWidget(m_hintLabel);
    auto* layout = new QHBoxLayout(this);
    // The table needs more room than the figure: its columns are sized to their texts.
    layout->addLayout(left, 2);
    layout->addLayout(right, 1);

    connect(m_figure, &BodyFigure::segmentClicked, this, &SensorSetupPage::assignSelectedNode);
    connect(m_presetButton, &QPushButton::clicked, this, [this] {
        applyPreset(static_cast<session::NodeSetupPreset>(m_presetCombo->currentData().toInt()));
    });
    connect(m_identifyButton, &QPushButton::clicked, this, &SensorSetupPage::identifySelectedNode);
    connect(m_applyButton, &QPushButton::clicked, this, &SensorSetupPage::applySetup);
    connect(m_calibrateButton, &QPushButton::clicked, this,
            &SensorSetupPage::openCalibrationWizard);
    connect(&controller, &session::SessionController::nodeIdentifying, this,
            &SensorSetupPage::onIdentifying);
    connect(&m_context, &WorkstationContext::currentPatientChanged, this,
            &SensorSetupPage::restorePatientSetup);
    // Status at most five times a second; new nodes (a Bluetooth scan finding more) add rows.
    m_refreshTimer.setInterval(200);
    connect(&m_refreshTimer, &QTimer::timeout, this, [this] {
        if (m_context.controller().configuredNodes().size() != m_knownNodeCount) {
            rebuildRows();
        }
        m_model->refresh();
    });
    m_refreshTimer.start();

    retranslate();
    rebuildRows();
    restorePatientSetup();
}

void SensorSetupPage::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
        rebuildRows();
    }
    QWidget::changeEvent(event);
}

void SensorSetupPage::retranslate() {
    m_presetLabel->setText(tr("Preset:"));
    for (int i = 0; i < m_presetCombo->count(); ++i) {
        m_presetCombo->setItemText(i, tr(kPresetNames[i]));
    }
    m_presetButton->setText(tr("Use preset"));
    m_presetButton->setToolTip(tr("Assign the nodes to the preset's segments (then Apply setup)."));
    m_identifyButton->setText(tr("Identify"));
    m_identifyButton->setToolTip(tr("Make the selected node blink so that you can find it."));
    m_applyButton->setText(tr("Apply setup"));
    m_applyButton->setToolTip(
        tr("Use this setup for the live view and remember it for the current patient."));
    m_calibrateButton->setText(tr("Calibrate..."));
    m_calibrateButton->setToolTip(tr("Magnetometer and posture calibration, step by step."));
    m_hintLabel->setText(
        tr("Select a node in the list, then click the segment it is strapped to. Grey segments "
           "have no node."));
}

void SensorSetupPage::rebuildRows() {
    const auto selected = selectedNode();
    const auto nodes = session::applyAssignments(
        [this] {
            auto all = m_context.controller().configuredNodes();
            for (auto& n : all) {
                n.assigned = false;
            }
            return all;
        }(),
        m_draft);
    m_knownNodeCount = m_context.controller().configuredNodes().size();
    m_model->setNodes(nodes);
    for (int row = 0; row < m_model->rowCount(); ++row) {
        const motion::NodeId id = m_model->nodeIdAt(row);
        auto* combo = new QComboBox(m_table);
        combo->setObjectName(QStringLiteral("segmentCombo-%1").arg(id));
        combo->addItem(tr("Not assigned"), -1);
        for (const auto& info : motion::segmentTable()) {
            if (info.segment != Segment::Neck) {
                combo->addItem(BodyFigure::segmentTitle(info.segment),
                               static_cast<int>(motion::index(info.segment)));
            }
        }
        const auto segment = segmentOfDraft(id);
        combo->setCurrentIndex(
            combo->findData(segment ? static_cast<int>(motion::index(*segment)) : -1));
        connect(combo, &QComboBox::activated, this, [this, id, combo] {
            const int choice = combo->currentData().toInt();
            assignNode(id, choice < 0 ? std::nullopt
                                      : std::optional<Segment>(static_cast<Segment>(choice)));
        });
        m_table->setIndexWidget(m_model->index(row, NodeStatusModel::SegmentColumn), combo);
    }
    // Every column as wide as its title and its texts, the segment's as its widest choice: at
    // 1280 px in German ("Rechter Unterschenkel", "Zuletzt kalibriert") nothing is cut.
    m_table->resizeColumnsToContents();
    int segmentWidth = m_table->horizontalHeader()->sectionSize(NodeStatusModel::SegmentColumn);
    for (int row = 0; row < m_model->rowCount(); ++row) {
        if (const QWidget* combo =
                m_table->indexWidget(m_model->index(row, NodeStatusModel::SegmentColumn))) {
            segmentWidth = std::max(segmentWidth, combo->sizeHint().width());
        }
    }
    m_table->horizontalHeader()->resizeSection(NodeStatusModel::SegmentColumn, segmentWidth);
    // Readings that arrive later ("100 %", a calibration time) must not wrap in a column sized
    // for the "–" shown before them.
    const QFontMetrics metrics = m_table->fontMetrics();
    const auto atLeast = [this, &metrics](int column, const QString& widest) {
        const int width = metrics.horizontalAdvance(widest) + 16; // the cell's margins
        if (m_table->horizontalHeader()->sectionSize(column) < width) {
            m_table->horizontalHeader()->resizeSection(column, width);
        }
    };
    QString widestState;
    for (const auto state :
         {session::NodeLinkState::Discovered, session::NodeLinkState::Connecting,
          session::NodeLinkState::Streaming, session::NodeLinkState::Lost,
          session::NodeLinkState::Reconnecting, session::NodeLinkState::Disconnected}) {
        const QString name = session::linkStateName(state);
        if (metrics.horizontalAdvance(name) > metrics.horizontalAdvance(widestState)) {
            widestState = name;
        }
    }
    atLeast(NodeStatusModel::LinkColumn, widestState);
    atLeast(NodeStatusModel::LossColumn, QLocale().toString(100.0, 'f', 1) + QStringLiteral(" %"));
    atLeast(NodeStatusModel::BatteryColumn, QStringLiteral("100 %"));
    atLeast(NodeStatusModel::CalibratedColumn, QStringLiteral("2026-12-31 23:59"));
    atLeast(NodeStatusModel::RssiColumn, QStringLiteral("-100 dBm"));
    if (selected) {
        selectNode(*selected);
    }
    showDraft();
}

QComboBox* SensorSetupPage::segmentCombo(motion::NodeId nodeId) const {
    const int row = m_model->rowOfNode(nodeId);
    return row < 0 ? nullptr
                   : qobject_cast<QComboBox*>(
                         m_table->indexWidget(m_model->index(row, NodeStatusModel::SegmentColumn)));
}

QString SensorSetupPage::shortLabel(motion::NodeId nodeId) const {
    const int row = m_model->rowOfNode(nodeId);
    const QString label = row >= 0 ? m_model->nodeLabelAt(row) : QString();
    // "Sim 03 (forearm_r)" -> "Sim 03": the segment is what the figure shows anyway.
    const qsizetype bracket = label.indexOf(QLatin1Char('('));
    return bracket > 0 ? label.left(bracket).trimmed()
                       : (label.isEmpty() ? QString::number(nodeId) : label);
}

void SensorSetupPage::showDraft() {
    m_figure->clearLabels();
    for (const auto& a : m_draft) {
        m_figure->setSegmentLabel(a.segment, shortLabel(a.nodeId));
    }
    const auto selected = selectedNode();
    m_figure->setSelectedSegment(selected ? segmentOfDraft(*selected) : std::nullopt);
    for (int row = 0; row < m_model->rowCount(); ++row) {
        if (auto* combo = segmentCombo(m_model->nodeIdAt(row))) {
            const auto segment = segmentOfDraft(m_model->nodeIdAt(row));
            combo->setCurrentIndex(
                combo->findData(segment ? static_cast<int>(motion::index(*segment)) : -1));
        }
    }
    const bool applied = m_draft == m_context.controller().nodeSetup();
    const QString simulated =
        m_context.controller().source().isSimulated() ? tr(" (simulated suit)") : QString();
    m_statusLabel->setText(
        applied
            ? tr("%n node(s) in use%1.", nullptr, static_cast<int>(m_draft.size())).arg(simulated)
            : tr("%n node(s) assigned, not applied yet: press Apply setup.", nullptr,
                 static_cast<int>(m_draft.size())));
}

std::optional<motion::NodeId> SensorSetupPage::selectedNode() const {
    if (m_table == nullptr || m_table->selectionModel() == nullptr) {
        return std::nullopt;
    }
    const auto rows = m_table->selectionModel()->selectedRows();
    if (rows.isEmpty()) {
        return std::nullopt;
    }
    return m_model->nodeIdAt(rows.front().row());
}

std::optional<Segment> SensorSetupPage::segmentOfDraft(motion::NodeId nodeId) const {
    for (const auto& a : m_draft) {
        if (a.nodeId == nodeId) {
            return a.segment;
        }
    }
    return std::nullopt;
}

bool SensorSetupPage::selectNode(motion::NodeId nodeId) {
    const int row = m_model->rowOfNode(nodeId);
    if (row < 0) {
        return false;
    }
    m_table->selectRow(row);
    m_figure->setSelectedSegment(segmentOfDraft(nodeId));
    return true;
}

void SensorSetupPage::assignSelectedNode(Segment segment) {
    const auto node = selectedNode();
    if (!node) {
        // Nothing selected: clicking a segment selects the node on it.
        for (const auto& a : m_draft) {
            if (a.segment == segment) {
                selectNode(a.nodeId);
                return;
            }
        }
        m_context.showStatus(tr("Select a node in the list first, then click its segment."));
        return;
    }
    assignNode(*node, segment);
}

void SensorSetupPage::assignNode(motion::NodeId nodeId, std::optional<Segment> segment) {
    std::erase_if(m_draft, [&](const session::NodeAssignment& a) {
        return a.nodeId == nodeId || (segment && a.segment == *segment);
    });
    if (segment) {
        m_draft.push_back({nodeId, *segment});
    }
    std::sort(m_draft.begin(), m_draft.end(), [](const auto& a, const auto& b) {
        return motion::index(a.segment) < motion::index(b.segment);
    });
    showDraft();
}

void SensorSetupPage::applyPreset(session::NodeSetupPreset preset) {
    m_draft = session::applyPreset(preset, m_context.controller().source().nodes());
    showDraft();
}

bool SensorSetupPage::applySetup() {
    session::SessionController& controller = m_context.controller();
    if (!controller.applyNodeSetup(m_draft)) {
        m_context.showError(tr("The sensor setup cannot change while recording; stop the "
                               "recording first."));
        return false;
    }
    if (const auto patient = m_context.currentPatientId()) {
        std::vector<storage::NodeSetupEntry> entries;
        for (const auto& a : m_draft) {
            storage::NodeSetupEntry entry;
            entry.nodeId = a.nodeId;
            entry.nodeKey = session::SessionController::nodeKeyOf(controller.source(), a.nodeId);
            if (entry.nodeKey.isEmpty()) {
                entry.nodeKey = QStringLiteral("node-%1").arg(a.nodeId);
            }
            const auto name = motion::segmentName(a.segment);
            entry.segment = QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
            entries.push_back(std::move(entry));
        }
        if (const auto stored = m_context.patients().setNodeSetup(*patient, entries); !stored) {
            m_context.showError(tr("The setup is in use but could not be remembered for the "
                                   "patient: %1")
                                    .arg(session::userMessage(stored.error())));
        }
    }
    showDraft();
    m_context.showStatus(
        tr("Sensor setup applied: %n node(s).", nullptr, static_cast<int>(m_draft.size())));
    return true;
}

void SensorSetupPage::restorePatientSetup() {
    const auto patient = m_context.currentPatientId();
    if (!patient) {
        return;
    }
    const auto stored = m_context.patients().nodeSetup(*patient);
    if (!stored) {
        m_context.showError(tr("The patient's sensor setup could not be read: %1")
                                .arg(session::userMessage(stored.error())));
        return;
    }
    if (stored->empty()) {
        return;
    }
    // Matched by node key, so the same physical node finds its segment whatever id it has now.
    const auto& source = m_context.controller().source();
    std::vector<session::NodeAssignment> setup;
    for (const auto& entry : *stored) {
        const auto segment = motion::segmentFromName(entry.segment.toStdString());
        if (!segment) {
            continue;
        }
        for (const auto& node : m_context.controller().configuredNodes()) {
            if (session::SessionController::nodeKeyOf(source, node.nodeId) == entry.nodeKey) {
                setup.push_back({node.nodeId, *segment});
                break;
            }
        }
    }
    if (setup.empty()) {
        m_context.showStatus(tr("None of the nodes remembered for this patient is here."));
        return;
    }
    std::sort(setup.begin(), setup.end(), [](const auto& a, const auto& b) {
        return motion::index(a.segment) < motion::index(b.segment);
    });
    m_draft = setup;
    if (!m_context.controller().isRecording()) {
        applySetup();
    }
    rebuildRows();
}

void SensorSetupPage::identifySelectedNode() {
    const auto node = selectedNode();
    if (!node) {
        m_context.showStatus(tr("Select the node to identify in the list."));
        return;
    }
    m_context.controller().identifyNode(*node, kIdentifySeconds);
}

void SensorSetupPage::onIdentifying(motion::NodeId nodeId, int seconds) {
    const auto segment = segmentOfDraft(nodeId);
    if (segment) {
        m_figure->setBlinking(*segment, true);
    }
    m_identifyLabel->setText(
        m_context.controller().source().isSimulated()
            ? tr("%1 is blinking for %2 s (simulated).").arg(shortLabel(nodeId)).arg(seconds)
            : tr("%1 is blinking for %2 s.").arg(shortLabel(nodeId)).arg(seconds));
    QTimer::singleShot(seconds * 1000, this, [this, segment] {
        if (segment) {
            m_figure->setBlinking(*segment, false);
        }
        m_identifyLabel->clear();
    });
}

CalibrationWizard* SensorSetupPage::wizard() const {
    return m_wizard;
}

void SensorSetupPage::openCalibrationWizard() {
    if (!m_wizard) {
        m_wizard = new CalibrationWizard(m_context, this);
        m_wizard->setAttribute(Qt::WA_DeleteOnClose);
    }
    // Non-modal: acquisition and the live view go on behind it.
    m_wizard->show();
    m_wizard->raise();
}

} // namespace rehab::ui
