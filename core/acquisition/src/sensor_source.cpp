// Shared state handling of every sensor source.
#include "rehab/acquisition/sensor_source.h"

namespace rehab::acquisition {

SensorSource::SensorSource(QObject* parent)
    : QObject(parent) {
    // Batches cross threads (source thread -> pipeline thread) through queued connections.
    qRegisterMetaType<SampleBatch>();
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

void SensorSource::setState(SourceState state) {
    if (state == m_state) {
        return;
    }
    m_state = state;
    Q_EMIT stateChanged(state);
}

} // namespace rehab::acquisition
