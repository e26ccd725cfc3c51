// What the UI knows of the sensor source: its nodes, their link state (battery, packet loss,
// signal) and the sample batches it delivers, as the session layer hands them on. The UI includes
// this header, not acquisition's; the source itself is reached through the SessionController.
#pragma once

#include "rehab/acquisition/node_status.h"
#include "rehab/acquisition/sensor_source.h"

namespace rehab::session {

using acquisition::linkStateName;
using acquisition::NodeDescriptor;
using acquisition::NodeLinkState;
using acquisition::NodeStatus;
using acquisition::NodeStatusList;
using acquisition::SampleBatch;
using acquisition::SensorSource;

} // namespace rehab::session
