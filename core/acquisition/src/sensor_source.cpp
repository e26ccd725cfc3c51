// Shared state handling of every sensor source.
#include "rehab/acquisition/sensor_source.h"

namespace rehab::acquisition {

SensorSource::SensorSource(QObject* parent)
    : QObject(parent) {
    // Batches cross threads (source thread -> pipeline thread) through queued connections.
    qRegisterMetaType<SampleBatch>();
    qRegisterMetaType<rehab::Error>("rehab::Error");
    qRegisterMetaType<SourceState>();
    qRegisterMetaType<NodeStatusList>();
}

SensorSource::~SensorSource() = default;

QString linkStateName(NodeLinkState state) {
    switch (state) {
    case NodeLinkState::Discovered:
        return SensorSource::tr("discovered");
    case NodeLinkState::Connecting:
        return SensorSource::tr("connecting");
    case NodeLinkState::Streaming:
        return SensorSource::tr("streaming");
    case NodeLinkState::Lost:
        return SensorSource::tr("lost");
    case NodeLinkState::Reconnecting:
        return SensorSource::tr("reconnecting");
    case NodeLinkState::Disconnected:
        return SensorSource::tr("disconnected");
    }
    return {};
}

std::vector<NodeDescriptor> fullBodyNodeSetup() {
    std::vector<NodeDescriptor> nodes;
    for (const auto& info : motion::segmentTable()) {
        if (info.segment == motion::Segment::Neck) {
            continue; // the neck has no node: it moves with the head
        }
        NodeDescriptor node;
        node.nodeId = static_cast<motion::NodeId>(nodes.size() + 1);
        node.segment = info.segment;
        const auto name = motion::segmentName(info.segment);
        node.label = SensorSource::tr("Node %1 (%2)")
                         .arg(node.nodeId, 2, 10, QLatin1Char('0'))
                         .arg(QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size())));
        nodes.push_back(node);
    }
    return nodes;
}

void SensorSource::setState(SourceState state) {
    if (m_state.exchange(state) == state) {
        return;
    }
    Q_EMIT stateChanged(state);
}

} // namespace rehab::acquisition
