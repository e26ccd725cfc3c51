// Shared state handling of every sensor source.
#include "rehab/acquisition/sensor_source.h"

namespace rehab::acquisition {

SensorSource::SensorSource(QObject* parent)
    : QObject(parent) {
    // Batches cross threads (source thread -> pipeline thread) through queued connections.
    qRegisterMetaType<SampleBatch>();
    qRegisterMetaType<SourceState>();
}

SensorSource::~SensorSource() = default;

void SensorSource::setState(SourceState state) {
    if (state == m_state) {
        return;
    }
    m_state = state;
    Q_EMIT stateChanged(state);
}

} // namespace rehab::acquisition
