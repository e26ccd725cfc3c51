// The magnetometer calibration dialog.
#include "rehab/ui/mag_calibration_dialog.h"

#include "rehab/session/user_message.h"

#include <QDateTime>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>
#include <cmath>

namespace rehab::ui {
namespace {

// Display rate for the progress figures; each update is one pass over the kept readings, so it
// runs on a timer rather than per sample.
constexpr int kProgressIntervalMs = 100;

const QString kRefusalStyle = QStringLiteral("QLabel { color: #b00020; }");
const QString kResultStyle = QStringLiteral("QLabel { color: #1b5e20; }");

} // namespace

MagCalibrationDialog::MagCalibrationDialog(const session::SensorSource& source,
                                           motion::NodeId nodeId, const QString& nodeLabel,
                                           motion::SensorCalibration previous,
                                           session::CalibrationStore calibrations,
                                           ApplyFunction apply, QWidget* parent)
    : QDialog(parent)
    , m_nodeId(nodeId)
    , m_calibration(std::move(previous))
    , m_calibrations(calibrations)
    , m_apply(std::move(apply)) {
    setModal(false);
    const QString simulated = source.isSimulated() ? tr(" (simulated node)") : QString();
    setWindowTitle(tr("Calibrate magnetometer: %1%2").arg(nodeLabel, simulated));

    auto* layout = new QVBoxLayout(this);
    auto* nodeLine = new QLabel(tr("Node: %1%2").arg(nodeLabel, simulated), this);
    nodeLine->setObjectName(QStringLiteral("nodeLabel"));
    layout->addWidget(nodeLine);
    auto* instruction = new QLabel(
        tr("Rotate the sensor slowly around all axes, away from metal, until the bar is full; "
           "then press Finish."),
        this);
    instruction->setWordWrap(true);
    layout->addWidget(instruction);
    m_progressBar = new QProgressBar(this);
    m_progressBar->setObjectName(QStringLiteral("magProgressBar"));
    m_progressBar->setRange(0, 100);
    m_progressBar->setValue(0);
    layout->addWidget(m_progressBar);
    m_coverageLabel = new QLabel(this);
    m_coverageLabel->setObjectName(QStringLiteral("magCoverageLabel"));
    layout->addWidget(m_coverageLabel);
    m_messageLabel = new QLabel(this);
    m_messageLabel->setObjectName(QStringLiteral("magMessageLabel"));
    m_messageLabel->setWordWrap(true);
    m_messageLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_messageLabel);

    auto* buttons = new QHBoxLayout;
    buttons->addStretch(1);
    m_tryAgainButton = new QPushButton(tr("Try again"), this);
    m_tryAgainButton->setObjectName(QStringLiteral("magTryAgainButton"));
    m_tryAgainButton->setVisible(false);
    m_finishButton = new QPushButton(tr("Finish"), this);
    m_finishButton->setObjectName(QStringLiteral("magFinishButton"));
    m_finishButton->setDefault(true);
    m_cancelButton = new QPushButton(tr("Cancel"), this);
    m_cancelButton->setObjectName(QStringLiteral("magCancelButton"));
    buttons->addWidget(m_tryAgainButton);
    buttons->addWidget(m_finishButton);
    buttons->addWidget(m_cancelButton);
    layout->addLayout(buttons);

    connect(m_finishButton, &QPushButton::clicked, this, [this] {
        if (m_state == State::Accepted) {
            accept();
        } else {
            finish();
        }
    });
    connect(m_tryAgainButton, &QPushButton::clicked, this, &MagCalibrationDialog::tryAgain);
    connect(m_cancelButton, &QPushButton::clicked, this, &QDialog::reject);
    // Queued: the source may emit on its own thread; the collector lives on this one.
    connect(&source, &session::SensorSource::samplesReady, this, &MagCalibrationDialog::addSamples,
            Qt::QueuedConnection);
    m_progressTimer.setInterval(kProgressIntervalMs);
    connect(&m_progressTimer, &QTimer::timeout, this, &MagCalibrationDialog::updateProgress);
    m_progressTimer.start();
    updateProgress();
    setMinimumWidth(460);
}

void MagCalibrationDialog::addSamples(const session::SampleBatch& batch) {
    if (m_state != State::Collecting) {
        return;
    }
    for (const auto& sample : batch) {
        // Interpolated samples were never measured; they would only repeat their neighbours.
        if (sample.nodeId == m_nodeId && !sample.interpolated) {
            m_collector.add(sample.sample.magMicroT);
        }
    }
}

void MagCalibrationDialog::updateProgress() {
    if (m_state != State::Collecting) {
        return;
    }
    m_progressBar->setValue(static_cast<int>(std::lround(100.0 * m_collector.progress())));
    m_coverageLabel->setText(
        tr("Directions covered: %1 % (%2 readings)")
            .arg(QLocale().toString(100.0 * m_collector.coverageFraction(), 'f', 0))
            .arg(m_collector.sampleCount()));
}

void MagCalibrationDialog::finish() {
    if (m_state != State::Collecting) {
        return;
    }
    updateProgress();
    const rehab::Result<motion::MagCalibration> result = m_collector.fit();
    if (!result) {
        showRefusal(session::userMessage(result.error()));
        return;
    }
    motion::acceptMagCalibration(m_calibration, result);
    m_calibration.calibratedAtUnixMs = QDateTime::currentMSecsSinceEpoch();
    QString storageError;
    if (const auto stored = m_calibrations.add(m_calibration)) {
        m_storedId = *stored;
    } else {
        storageError = session::userMessage(stored.error());
    }
    // Applied even if storing failed: the correction is right for this session either way, and
    // the message says it will not be there next time.
    if (m_apply) {
        m_apply(m_calibration.mag);
    }
    showResult(m_calibration.mag, storageError);
    if (storageError.isEmpty()) {
        Q_EMIT calibrationStored(QString::fromStdString(m_calibration.nodeKey));
    }
}

void MagCalibrationDialog::tryAgain() {
    if (m_state != State::Refused) {
        return;
    }
    m_collector.reset();
    m_state = State::Collecting;
    m_messageLabel->clear();
    m_messageLabel->setStyleSheet(QString());
    m_tryAgainButton->setVisible(false);
    m_finishButton->setEnabled(true);
    updateProgress();
}

void MagCalibrationDialog::showRefusal(const QString& message) {
    m_state = State::Refused;
    m_messageLabel->setStyleSheet(kRefusalStyle);
    m_messageLabel->setText(tr("Not calibrated: %1").arg(message));
    m_tryAgainButton->setVisible(true);
    m_finishButton->setEnabled(false);
}

void MagCalibrationDialog::showResult(const motion::MagCalibration& mag,
                                      const QString& storageError) {
    m_state = State::Accepted;
    m_progressBar->setValue(100);
    m_coverageLabel->setText(tr("Directions covered: %1 % (%2 readings)")
                                 .arg(QLocale().toString(100.0 * mag.coverageFraction, 'f', 0))
                                 .arg(mag.sampleCount));
    QString text =
        tr("Calibrated. Hard iron: (%1, %2, %3) µT. Field strength: %4 µT. Spread of the field "
           "strength: %5 % raw -> %6 % corrected. Directions covered: %7 %. Condition number: "
           "%8.")
            .arg(QLocale().toString(mag.hardIronMicroT.x(), 'f', 1))
            .arg(QLocale().toString(mag.hardIronMicroT.y(), 'f', 1))
            .arg(QLocale().toString(mag.hardIronMicroT.z(), 'f', 1))
            .arg(QLocale().toString(mag.fieldStrengthMicroT, 'f', 1))
            .arg(QLocale().toString(mag.rawResidualPercent, 'f', 2))
            .arg(QLocale().toString(mag.residualPercent, 'f', 2))
            .arg(QLocale().toString(100.0 * mag.coverageFraction, 'f', 0))
            .arg(mag.conditionNumber, 0, 'g', 3);
    if (storageError.isEmpty()) {
        m_messageLabel->setStyleSheet(kResultStyle);
        text += QLatin1Char(' ') + tr("Stored and applied to the running session.");
    } else {
        m_messageLabel->setStyleSheet(kRefusalStyle);
        text +=
            QLatin1Char(' ') +
            tr("Applied to the running session, but it could not be stored: %1").arg(storageError);
    }
    m_messageLabel->setText(text);
    m_finishButton->setText(tr("Close"));
    m_finishButton->setEnabled(true);
    m_tryAgainButton->setVisible(false);
    m_cancelButton->setVisible(false);
}

} // namespace rehab::ui
