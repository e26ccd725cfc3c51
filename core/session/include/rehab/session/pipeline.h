// The live pipeline: sensor samples -> orientation fusion per node -> segment orientations ->
// forward kinematics -> joint angles, published into a PipelineOutput. It is a QObject so that it
// can live on a worker thread and receive batches through queued connections, but processBatch()
// itself is plain computation and is called directly by the tests.
#pragma once

#include "rehab/acquisition/sensor_source.h"
#include "rehab/motion/body_model.h"
#include "rehab/motion/orientation_filter.h"
#include "rehab/motion/range_of_motion.h"
#include "rehab/session/pipeline_output.h"

#include <QObject>
#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace rehab::session {

class Pipeline : public QObject {
    Q_OBJECT
public:
    explicit Pipeline(std::shared_ptr<PipelineOutput> output, QObject* parent = nullptr);

    /// Sets which node sits on which segment and the subject's body; resets every filter and the
    /// output. Nodes on the same segment: the first one wins. Returns false (and keeps the previous
    /// setup) for an invalid body height.
    bool configure(const std::vector<acquisition::NodeDescriptor>& nodes, double sampleRateHz,
                   double subjectHeightM);

    /// Starts accumulating the range of motion of every angle; clears any previous accumulation.
    void beginRecording();
    /// Stops accumulating and returns what was accumulated since beginRecording().
    motion::RangeAccumulator endRecording();
    bool isRecording() const { return m_recording; }

    /// Samples with unknown node ids or going backwards in time for their node are dropped and
    /// counted.
    std::uint64_t droppedSampleCount() const { return m_droppedSamples; }

public Q_SLOTS:
    void processBatch(const rehab::acquisition::SampleBatch& batch);

private:
    struct NodeState {
        motion::NodeId nodeId = 0;
        motion::Segment segment = motion::Segment::Pelvis;
        motion::ComplementaryFilter filter;
        std::optional<double> lastTimeS;
    };

    NodeState* findNode(motion::NodeId id);
    void finishFrame(double timeS);
    motion::Pose assemblePose(double timeS) const;

    std::shared_ptr<PipelineOutput> m_output;
    std::vector<NodeState> m_nodes;
    /// Index into m_nodes of the node on each segment, or -1.
    std::array<int, motion::kSegmentCount> m_nodeOfSegment{};
    std::optional<motion::BodyModel> m_body;
    double m_sampleRateHz = 100.0;
    double m_pelvisHeightM = 0.0;
    std::uint64_t m_frameSequence = 0;
    std::uint64_t m_droppedSamples = 0;
    bool m_recording = false;
    motion::RangeAccumulator m_range;
    LiveFrame m_frame; // reused for every frame so the hot path does not allocate
};

} // namespace rehab::session
