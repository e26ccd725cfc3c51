// The magnetometer calibration of one node while the session keeps running: the dialog collects the
// node's raw magnetometer readings from the source, shows how far the capture has come, fits the
// hard- and soft-iron correction on Finish, and on success stores it and hands it to the live
// pipeline. A refused fit says why and keeps the previous calibration. Non-modal: open it with
// show(), never exec(), so acquisition and display go on.
#pragma once

#include "rehab/motion/mag_calibration.h"
#include "rehab/motion/sensor_calibration.h"
#include "rehab/session/calibration_store.h"
#include "rehab/session/source_types.h"

#include <QDialog>
#include <QTimer>
#include <functional>

QT_BEGIN_NAMESPACE
class QLabel;
class QProgressBar;
class QPushButton;
QT_END_NAMESPACE

namespace rehab::ui {

class MagCalibrationDialog : public QDialog {
    Q_OBJECT
public:
    enum class State { Collecting, Refused, Accepted };

    /// Applies an accepted magnetometer calibration to the live pipeline.
    using ApplyFunction = std::function<void(const motion::MagCalibration&)>;

    /// `previous` is the node's calibration in use now; an accepted fit replaces only its
    /// magnetometer part. The source and database must outlive the dialog.
    MagCalibrationDialog(const session::SensorSource& source, motion::NodeId nodeId,
                         const QString& nodeLabel, motion::SensorCalibration previous,
                         session::CalibrationStore calibrations, ApplyFunction apply,
                         QWidget* parent = nullptr);

    State state() const { return m_state; }
    motion::NodeId nodeId() const { return m_nodeId; }
    const motion::MagCalibrationCollector& collector() const { return m_collector; }
    /// The node's calibration: the previous one until a fit is accepted.
    const motion::SensorCalibration& calibration() const { return m_calibration; }
    /// The id of the stored record after an accepted fit, 0 before.
    std::int64_t storedCalibrationId() const { return m_storedId; }

    // Object names the tests find these parts by (findChild); keep them stable:
    // - "magProgressBar" (QProgressBar)
    // - "magCoverageLabel" (QLabel)
    // - "magMessageLabel" (QLabel)
    // - "magFinishButton" (QPushButton)
    // - "magTryAgainButton" (QPushButton)
    // - "magCancelButton" (QPushButton)

public Q_SLOTS:
    /// Offers a batch from the source; readings of this node are collected while collecting.
    void addSamples(const rehab::session::SampleBatch& batch);
    /// Fits the collected readings; stores and applies an accepted fit, shows a refusal.
    void finish();
    /// Discards the readings and collects again (after a refusal).
    void tryAgain();

Q_SIGNALS:
    /// An accepted calibration was stored under this node key (and applied).
    void calibrationStored(const QString& nodeKey);

private:
    void updateProgress();
    void showRefusal(const QString& message);
    void showResult(const motion::MagCalibration& mag, const QString& storageError);

    motion::NodeId m_nodeId = 0;
    motion::SensorCalibration m_calibration;
    session::CalibrationStore m_calibrations;
    ApplyFunction m_apply;
    motion::MagCalibrationCollector m_collector;
    State m_state = State::Collecting;
    std::int64_t m_storedId = 0;
    QTimer m_progressTimer;

    QProgressBar* m_progressBar = nullptr;
    QLabel* m_coverageLabel = nullptr;
    QLabel* m_messageLabel = nullptr;
    QPushButton* m_finishButton = nullptr;
    QPushButton* m_tryAgainButton = nullptr;
    QPushButton* m_cancelButton = nullptr;
};

} // namespace rehab::ui
