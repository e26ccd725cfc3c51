// Processing a stored session again and storing the result (see the header).
#include "rehab/session/stored_result.h"

#include "rehab/motion/recording_angles.h"

#include <QMetaObject>
#include <QThread>
#include <algorithm>
#include <limits>
#include <span>
#include <sstream>
#include <string>

namespace rehab::session {

double exerciseStartOf(const std::vector<storage::Marker>& markers, double firstSampleS) {
    double startS = firstSampleS;
    for (const storage::Marker& marker : markers) {
        // "# phase <t0> <t1> <kind> [segment]", as the import writes a header's phase line.
        if (!marker.label.startsWith(QLatin1String("# phase "))) {
            continue;
        }
        std::istringstream fields(marker.label.mid(8).toStdString());
        double t0S = 0.0;
        double t1S = 0.0;
        if (fields >> t0S >> t1S) {
            startS = std::max(startS, t1S);
        }
    }
    return startS;
}

std::vector<motion::AngleSummary>
rangeSummariesOf(const std::array<motion::AngleSummary, motion::kAngleChannelCount>& summaries) {
    std::vector<motion::AngleSummary> ranges;
    for (const motion::AngleChannelInfo& info : motion::angleChannelTable()) {
        ranges.push_back(summaries[motion::index(info.channel)]);
    }
    return ranges;
}

storage::ProcessedSessionResult resultOfTimeline(const SessionTimeline& timeline,
                                                 double exerciseStartS,
                                                 const StoredResultOptions& options) {
    storage::ProcessedSessionResult result;
    result.estimatorVersion = motion::kEstimatorVersion;
    result.estimator = QString::fromStdString(motion::estimatorDescription(
        estimatorSettingsOf(options.playback.pipeline), options.playback.offline));
    result.timesS.reserve(timeline.frames.size());
    for (const BodyFrame& frame : timeline.frames) {
        result.timesS.push_back(frame.timeS);
    }
    for (const motion::AngleChannelInfo& info : motion::angleChannelTable()) {
        std::vector<double>& values = result.anglesRad[motion::index(info.channel)];
        values.reserve(timeline.frames.size());
        for (const BodyFrame& frame : timeline.frames) {
            values.push_back(frame.anglesRad[motion::index(info.channel)]);
        }
    }
    result.ranges = rangeSummariesOf(motion::summarizeExercise(
        result.timesS, result.anglesRad, exerciseStartS, options.limits, options.repetitions));
    return result;
}

Result<storage::ProcessedSessionResult> reprocessStoredSession(storage::Database& database,
                                                               std::int64_t sessionId,
                                                               const StoredResultOptions& options) {
    auto input = readStoredSession(database, sessionId, options.playback);
    Result<SessionTimeline> timeline =
        input ? playStoredSession(*input) : Result<SessionTimeline>(tl::unexpected(input.error()));
    const QString estimator = QString::fromStdString(motion::estimatorDescription(
        estimatorSettingsOf(options.playback.pipeline), options.playback.offline));
    if (!timeline) {
        const QString why = QString::fromStdString(timeline.error().message);
        // A session that is not there has nothing to mark.
        if (database.sessions().get(sessionId)) {
            (void)database.sessions().markResultFailed(sessionId, motion::kEstimatorVersion,
                                                       estimator, why);
        }
        return fail(timeline.error().code,
                    REHAB_TR_NOOP("rehab::session::StoredResult",
                                  "Session %1 could not be processed again; its raw samples are "
                                  "kept and it has no summary: %2"),
                    sessionId, timeline.error());
    }
    const double firstS =
        input->recording.samples.empty() ? 0.0 : input->recording.samples.front().sample.timeS;
    storage::ProcessedSessionResult result =
        resultOfTimeline(*timeline, exerciseStartOf(input->markers, firstS), options);
    if (auto stored = database.sessions().storeResult(sessionId, result); !stored) {
        return fail(stored.error().code,
                    REHAB_TR_NOOP("rehab::session::StoredResult",
                                  "The result of session %1 could not be stored; the session keeps "
                                  "the angles computed while recording: %2"),
                    sessionId, stored.error());
    }
    return result;
}

// StoredResultWorker ----------------------------------------------------------------------------

struct StoredResultWorker::Impl {
    storage::ConnectionSettings settings;
    QThread thread;
    QObject* context = nullptr; ///< lives on `thread`; queued jobs run in its event loop
    std::unique_ptr<storage::Database> database; ///< opened and used on `thread` only
};

StoredResultWorker::StoredResultWorker(storage::ConnectionSettings settings, QObject* parent)
    : QObject(parent)
    , m_impl(std::make_unique<Impl>()) {
    m_impl->settings = std::move(settings);
    m_impl->context = new QObject;
    m_impl->context->moveToThread(&m_impl->thread);
    m_impl->thread.setObjectName(QStringLiteral("stored-result"));
    m_impl->thread.start(QThread::LowPriority);
}

StoredResultWorker::~StoredResultWorker() {
    // Queued after every job, so the queued work is done first; the connection closes on its
    // own thread.
    Impl* impl = m_impl.get();
    QMetaObject::invokeMethod(
        impl->context,
        [impl] {
            impl->database.reset();
            impl->thread.quit();
        },
        Qt::QueuedConnection);
    impl->thread.wait();
    delete impl->context;
}

void StoredResultWorker::process(std::int64_t sessionId, const StoredResultOptions& options) {
    Impl* impl = m_impl.get();
    QMetaObject::invokeMethod(
        impl->context,
        [this, impl, sessionId, options] {
            if (!impl->database) {
                auto opened = storage::Database::open(impl->settings);
                if (!opened) {
                    Q_EMIT finished(sessionId, false,
                                    QString::fromStdString(opened.error().message));
                    return;
                }
                impl->database = std::move(*opened);
            }
            auto result = reprocessStoredSession(*impl->database, sessionId, options);
            Q_EMIT finished(sessionId, result.has_value(),
                            result ? QString() : QString::fromStdString(result.error().message));
        },
        Qt::QueuedConnection);
}

} // namespace rehab::session
