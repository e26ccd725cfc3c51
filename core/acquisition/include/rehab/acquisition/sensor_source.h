// The one interface behind which every source of inertial samples sits: real Bluetooth LE nodes,
// the simulated sensor suit, and the replay of a recording. The session pipeline only ever sees
// this.
#pragma once

#include "rehab/acquisition/node_status.h"
#include "rehab/motion/body_model.h"
#include "rehab/motion/imu_sample.h"

#include <QMetaType>
#include <QObject>
#include <QString>
#include <atomic>
#include <vector>

namespace rehab::acquisition {

/// Samples of one or more nodes, in time order. Signals carry batches by value.
using SampleBatch = std::vector<motion::NodeSample>;

/// A node as the source knows it: which body segment it is strapped to.
struct NodeDescriptor {
    motion::NodeId nodeId = 0;
    motion::Segment segment = motion::Segment::Pelvis;
    QString label; ///< what the user sees, e.g. "Sim 03 (upper_arm_r)"
    /// False for a node the source has found but nobody has put on a segment yet (a WitMotion
    /// sensor, a node outside the session's setup): it is listed, not fused; `segment` is then
    /// meaningless.
    bool assigned = true;
};

/// The full-body setup: node ids 1-15 on every segment but the neck, in body-model table order
/// (pelvis, thorax, head, upper arms, forearms, hands, thighs, shanks, feet; left before right).
/// The simulated suit uses it, and so does Bluetooth until a session's own setup assigns nodes.
std::vector<NodeDescriptor> fullBodyNodeSetup();

enum class SourceState { Idle, Streaming, Stopped, Failed };

class SensorSource : public QObject {
    Q_OBJECT
public:
    explicit SensorSource(QObject* parent = nullptr);
    ~SensorSource() override;

    /// What the user sees as the source's name. A simulated source says so.
    virtual QString description() const = 0;
    /// True when the samples are synthetic; every place that shows them must label them as
    /// simulated.
    virtual bool isSimulated() const = 0;
    virtual std::vector<NodeDescriptor> nodes() const = 0;
    virtual double sampleRateHz() const = 0;

    /// Safe to read from any thread (the source itself may live on the acquisition thread).
    SourceState state() const { return m_state.load(); }

    /// A snapshot of every node's link state and packet loss; safe to call from the UI thread
    /// at display rate. Sources without links (replay) return an empty list.
    virtual NodeStatusList nodeStatus() const { return {}; }

    /// Makes the node blink its LED for `seconds` (1..30) so that the clinician finds it on the
    /// patient (protocol command 0x05). True when the request went out; nodeIdentifying() follows.
    /// Sources without nodes to blink (replay) refuse.
    virtual bool identifyNode(motion::NodeId nodeId, int seconds) {
        static_cast<void>(nodeId);
        static_cast<void>(seconds);
        return false;
    }

public Q_SLOTS:
    /// Starts streaming; samplesReady follows on this object's thread. Errors go to errorOccurred.
    /// start(), stop() and identifyNode() are called on the source's thread (a session moves its
    /// source to the acquisition thread and calls them there); description(), nodes(),
    /// isSimulated(), sampleRateHz(), nodeStatus() and state() are safe from any thread.
    virtual void start() = 0;
    virtual void stop() = 0;

Q_SIGNALS:
    void samplesReady(const rehab::acquisition::SampleBatch& batch);
    void stateChanged(rehab::acquisition::SourceState state);
    /// What went wrong, untranslated with its arguments (rehab::session::userMessage() shows it
    /// in the user's language); Device for the nodes and the adapter, InvalidInput for a request
    /// or a configuration out of range.
    void errorOccurred(const rehab::Error& error);
    /// Some node's status changed (state, or its loss figures moved on); poll nodeStatus().
    void nodeStatusChanged();
    /// The node was asked to blink for `seconds` (identifyNode()).
    void nodeIdentifying(rehab::motion::NodeId nodeId, int seconds);

protected:
    void setState(SourceState state);

private:
    std::atomic<SourceState> m_state{SourceState::Idle};
};

} // namespace rehab::acquisition

Q_DECLARE_METATYPE(rehab::acquisition::SampleBatch)
Q_DECLARE_METATYPE(rehab::acquisition::SourceState)
