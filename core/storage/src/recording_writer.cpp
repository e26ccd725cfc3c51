// The recording writer: a queue filled by producers and drained by one storage thread that owns its
// own connection and commits a batch transaction at least every commitIntervalMs.
#include "rehab/storage/recording_writer.h"

#include "audit_chain.h"
#include "chunk_codec.h"
#include "rehab/motion/units.h"
#include "session_store.h"
#include "sql_connection.h"

#include <QThread>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <ctime>
#include <future>
#include <map>
#include <mutex>
#include <span>

using namespace Qt::StringLiterals;

namespace rehab::storage {

using detail::sqlInteger;

namespace {

/// A batch this large is committed at once instead of at the next interval. In real time it is
/// never reached (the largest suit, 15 nodes at 200 Hz, queues 1,500 samples in 500 ms); it bounds
/// the queue when a producer runs faster than real time (an import, the soak run unpaced): at
/// 85 times real time a 500 ms interval held 42 s of session data, some 20 MB.
constexpr std::size_t kEarlyCommitSamples = 20000;

double threadCpuS() {
    timespec now{};
    if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now) != 0)
        return 0.0;
    return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

/// Most raw samples of one node in one stored chunk. Small blobs (about 0.5 kB at 20 samples) fill
/// SQLite's 4 KiB pages well (a 1.5 kB blob of 50 samples left a quarter to a half of its page
/// empty) and stay below PostgreSQL's 2 kB out-of-line (TOAST) threshold; docs/performance.md,
/// "Storage", has the growth this gives.
constexpr std::size_t kMaxSamplesPerChunk = 20;
/// Rows of one multi-row INSERT (7 bound values each: well below SQLite's and PostgreSQL's limits).
constexpr int kRowsPerInsert = 128;

/// Rows of one table collected during a commit and inserted by multi-row INSERTs: one statement
/// to prepare and run per up to 128 rows instead of one per chunk (docs/performance.md, "Storage",
/// has the writer CPU this gives).
class RowInserter {
public:
    RowInserter(const detail::SqlConnection& connection, QString what, QString insertPrefix,
                int columns)
        : m_connection(connection)
        , m_what(std::move(what))
        , m_prefix(std::move(insertPrefix))
        , m_columns(columns) {}

    Result<void> add(QVariantList row) {
        m_values.append(std::move(row));
        if (++m_rows >= kRowsPerInsert)
            return flush();
        return {};
    }

    Result<void> flush() {
        if (m_rows == 0)
            return {};
        QString placeholders = u"("_s;
        for (int c = 0; c < m_columns; ++c)
            placeholders += c == 0 ? u"?"_s : u", ?"_s;
        placeholders += u")"_s;
        QString sql = m_prefix + u" VALUES "_s;
        for (int r = 0; r < m_rows; ++r) {
            if (r > 0)
                sql += u", "_s;
            sql += placeholders;
        }
        Result<QSqlQuery> stored = m_connection.run(m_what, sql, m_values);
        m_values.clear();
        m_rows = 0;
        if (!stored)
            return tl::unexpected(stored.error());
        return {};
    }

private:
    const detail::SqlConnection& m_connection;
    QString m_what;
    QString m_prefix;
    int m_columns;
    QVariantList m_values;
    int m_rows = 0;
};

/// What one commit writes, taken from the queue in one swap.
struct Batch {
    std::vector<motion::NodeSample> samples;
    std::vector<AngleFrame> angles;
    std::vector<Marker> markers;
    bool empty() const { return samples.empty() && angles.empty() && markers.empty(); }
};

/// Per-node bookkeeping across commits (writer thread only).
struct NodeTrack {
    std::int64_t nextChunk = 0;
    std::optional<double> lastTimeS;
};

} // namespace

struct RecordingWriter::Impl {
    Impl(RecordingWriter* owner, ConnectionSettings connectionSettings,
         RecordingWriterOptions writerOptions)
        : q(owner)
        , settings(std::move(connectionSettings))
        , options(writerOptions) {}

    void run(const SessionRecord& session, std::promise<Result<std::int64_t>>& started);
    Result<void> commit(const detail::SqlConnection& connection, Batch& batch, bool final);
    void fail(const detail::SqlConnection* connection, const Error& error);

    RecordingWriter* q;
    ConnectionSettings settings;
    RecordingWriterOptions options;
    QThread* thread = nullptr;

    mutable std::mutex mutex;
    std::condition_variable wake;     // producers and finish() -> writer
    std::condition_variable progress; // writer -> flush() / finish()
    Batch pending;
    bool stopRequested = false;
    bool finishRequested = false;
    double finishDurationS = 0.0;
    std::vector<AngleSummary> finishRanges;
    std::vector<HeadingAnchorRecord> finishAnchors;
    std::optional<std::vector<ProtocolStep>> finishProtocol;
    std::uint64_t flushRequested = 0;
    std::uint64_t flushServed = 0;
    State state = State::Idle;
    std::int64_t sessionId = 0;
    std::optional<Error> error;
    RecordingWriterStats stats;
    UnknownNodeTally unknownNodes;

    // Writer thread only.
    std::map<motion::NodeId, NodeTrack> nodes;
    std::int64_t nextAngleChunk = 0;
    std::optional<double> firstTimeS;
    double lastTimeS = 0.0;
    double sampleRateHz = 0.0;
};

void RecordingWriter::Impl::fail(const detail::SqlConnection* connection, const Error& failure) {
    // Keep what was written: a session that cannot be closed properly is marked interrupted if the
    // database still takes that small write, and is found by the next open's recovery otherwise.
    if (connection != nullptr && sessionId != 0)
        (void)detail::markInterrupted(*connection, sessionId);
    {
        const std::lock_guard lock(mutex);
        error = failure;
        state = State::Failed;
        flushServed = flushRequested;
    }
    progress.notify_all();
    Q_EMIT q->errorOccurred(failure);
}

Result<void> RecordingWriter::Impl::commit(const detail::SqlConnection& connection, Batch& batch,
                                           bool final) {
    detail::Transaction transaction(connection);
    if (Result<void> r = transaction.begin(true); !r)
        return r;

    // Raw samples, grouped per node in arrival order (stable sort keeps each node's time order).
    std::stable_sort(batch.samples.begin(), batch.samples.end(),
                     [](const motion::NodeSample& a, const motion::NodeSample& b) {
                         return a.nodeId < b.nodeId;
                     });
    RowInserter sampleRows(connection, u"store the recording"_s,
                           u"INSERT INTO sample_chunks (session_id, node_id, chunk_index, "
                           u"start_time_s, end_time_s, sample_count, data)"_s,
                           7);
    RowInserter angleRows(connection, u"store the joint angles"_s,
                          u"INSERT INTO angle_chunks (session_id, channel, chunk_index, "
                          u"start_time_s, end_time_s, sample_count, data)"_s,
                          7);
    std::int64_t committedSamples = 0;
    std::int64_t dropped = 0;
    std::vector<motion::ImuSample> chunk;
    const double nominalPeriodS = sampleRateHz > 0.0 ? 1.0 / sampleRateHz : 0.0;
    for (std::size_t i = 0; i < batch.samples.size();) {
        const motion::NodeId nodeId = batch.samples[i].nodeId;
        NodeTrack& track = nodes[nodeId];
        const auto writeChunk = [&]() -> Result<void> {
            if (chunk.empty())
                return {};
            // Split evenly into pieces of at most kMaxSamplesPerChunk.
            const std::size_t pieces =
                (chunk.size() + kMaxSamplesPerChunk - 1) / kMaxSamplesPerChunk;
            std::size_t from = 0;
            for (std::size_t p = 0; p < pieces; ++p) {
                const std::size_t to = chunk.size() * (p + 1) / pieces;
                const std::span<const motion::ImuSample> piece(chunk.data() + from, to - from);
                const double startS = piece.front().timeS;
                if (Result<void> r =
                        sampleRows.add({sqlInteger(sessionId), sqlInteger(nodeId),
                                        sqlInteger(track.nextChunk++), startS, piece.back().timeS,
                                        sqlInteger(static_cast<std::int64_t>(piece.size())),
                                        detail::encodeSampleChunk(piece, startS)});
                    !r)
                    return r;
                from = to;
            }
            committedSamples += static_cast<std::int64_t>(chunk.size());
            chunk.clear();
            return {};
        };
        for (; i < batch.samples.size() && batch.samples[i].nodeId == nodeId; ++i) {
            const motion::ImuSample& s = batch.samples[i].sample;
            if (!std::isfinite(s.timeS) || (track.lastTimeS && s.timeS < *track.lastTimeS)) {
                ++dropped; // a timeline must not run backwards
                continue;
            }
            if (track.lastTimeS && nominalPeriodS > 0.0 &&
                s.timeS - *track.lastTimeS > options.gapFactor * nominalPeriodS) {
                if (Result<QSqlQuery> r = connection.run(
                        u"mark a gap in the recording"_s,
                        u"INSERT INTO recording_gaps (session_id, node_id, from_s, to_s) "
                        u"VALUES (?, ?, ?, ?)"_s,
                        {sqlInteger(sessionId), sqlInteger(nodeId), *track.lastTimeS, s.timeS});
                    !r)
                    return tl::unexpected(r.error());
            }
            if (!chunk.empty() && s.timeS - chunk.front().timeS > options.maxChunkDurationS) {
                if (Result<void> r = writeChunk(); !r)
                    return r;
            }
            chunk.push_back(s);
            track.lastTimeS = s.timeS;
            if (!firstTimeS)
                firstTimeS = s.timeS;
            lastTimeS = std::max(lastTimeS, s.timeS);
        }
        if (Result<void> r = writeChunk(); !r)
            return r;
    }
    if (Result<void> r = sampleRows.flush(); !r)
        return r;

    // Joint angles: one chunk per channel, frames shared by all channels.
    std::int64_t committedFrames = 0;
    if (!batch.angles.empty()) {
        std::vector<double> times;
        std::vector<double> values;
        std::size_t begin = 0;
        while (begin < batch.angles.size()) {
            std::size_t end = begin;
            const double startS = batch.angles[begin].timeS;
            while (end < batch.angles.size() &&
                   batch.angles[end].timeS - startS <= options.maxChunkDurationS &&
                   batch.angles[end].timeS >= startS)
                ++end;
            end = std::max(end, begin + 1);
            times.clear();
            for (std::size_t k = begin; k < end; ++k)
                times.push_back(batch.angles[k].timeS);
            const std::int64_t chunkIndex = nextAngleChunk++;
            for (const motion::AngleChannelInfo& info : motion::angleChannelTable()) {
                values.clear();
                for (std::size_t k = begin; k < end; ++k)
                    values.push_back(
                        motion::radToDeg(batch.angles[k].anglesRad[motion::index(info.channel)]));
                if (Result<void> r =
                        angleRows.add({sqlInteger(sessionId), detail::angleName(info.channel),
                                       sqlInteger(chunkIndex), startS, times.back(),
                                       sqlInteger(static_cast<std::int64_t>(times.size())),
                                       detail::encodeAngleChunk(times, values, startS)});
                    !r)
                    return r;
            }
            committedFrames += static_cast<std::int64_t>(end - begin);
            if (!firstTimeS)
                firstTimeS = startS;
            lastTimeS = std::max(lastTimeS, times.back());
            begin = end;
        }
    }
    if (Result<void> r = angleRows.flush(); !r)
        return r;

    for (const Marker& marker : batch.markers) {
        if (Result<QSqlQuery> r =
                connection.run(u"store a marker"_s,
                               u"INSERT INTO markers (session_id, time_s, label, created_at_utc) "
                               u"VALUES (?, ?, ?, ?)"_s,
                               {sqlInteger(sessionId), marker.timeS, detail::nonNull(marker.label),
                                detail::utcText(QDateTime::currentDateTimeUtc())});
            !r)
            return tl::unexpected(r.error());
    }

    const double durationS = final ? finishDurationS : (firstTimeS ? lastTimeS - *firstTimeS : 0.0);
    if (final) {
        if (Result<void> r =
                detail::insertSummaries(connection, sessionId, finishRanges, sampleRateHz);
            !r)
            return r;
        if (finishProtocol) {
            if (Result<void> r =
                    detail::replaceProtocolSteps(connection, sessionId, *finishProtocol);
                !r)
                return r;
        }
        for (const HeadingAnchorRecord& anchor : finishAnchors) {
            const auto& quat = anchor.qWorldFromSensor;
            if (!std::isfinite(anchor.timeS) ||
                !std::all_of(quat.begin(), quat.end(), [](double v) { return std::isfinite(v); }))
                continue;
            if (Result<QSqlQuery> r = connection.run(
                    u"store a heading anchor"_s,
                    u"INSERT INTO session_heading_anchors (session_id, node_id, time_s, qw, qx, "
                    u"qy, qz) VALUES (?, ?, ?, ?, ?, ?, ?)"_s,
                    {sqlInteger(sessionId), static_cast<int>(anchor.nodeId), anchor.timeS, quat[0],
                     quat[1], quat[2], quat[3]});
                !r)
                return tl::unexpected(r.error());
        }
    }
    if (Result<QSqlQuery> r = connection.run(
            u"update the session"_s,
            final ? u"UPDATE sessions SET last_commit_utc = ?, duration_s = ?, status = "
                    u"'complete', recorder = NULL WHERE id = ?"_s
                  : u"UPDATE sessions SET last_commit_utc = ?, duration_s = ? WHERE id = ?"_s,
            {detail::utcText(QDateTime::currentDateTimeUtc()), durationS, sqlInteger(sessionId)});
        !r)
        return tl::unexpected(r.error());
    if (Result<void> r = transaction.commit(); !r)
        return r;

    {
        const std::lock_guard lock(mutex);
        ++stats.committedBatches;
        stats.committedSamples += committedSamples;
        stats.committedAngleFrames += committedFrames;
        stats.droppedSamples += dropped;
        stats.lastCommittedTimeS = lastTimeS;
        stats.writerCpuS = threadCpuS();
    }
    return {};
}

void RecordingWriter::Impl::run(const SessionRecord& session,
                                std::promise<Result<std::int64_t>>& started) {
    detail::SqlConnection connection(settings);
    if (Result<void> r = detail::openExisting(connection); !r) {
        started.set_value(tl::unexpected(r.error()));
        return;
    }
    {
        sampleRateHz = session.sampleRateHz;
        detail::Transaction transaction(connection);
        Result<std::int64_t> id = [&]() -> Result<std::int64_t> {
            if (Result<void> r = transaction.begin(true); !r)
                return tl::unexpected(r.error());
            Result<std::int64_t> inserted = detail::insertSession(
                connection, session, SessionStatus::Recording, detail::recorderIdentity());
            if (!inserted)
                return inserted;
            // Every session created is audited, by whoever the session names as its clinician.
            if (Result<void> r = detail::writeAudit(
                    connection, session.clinician, u"create"_s, session.patientId,
                    u"session %1 recording started"_s.arg(*inserted));
                !r)
                return tl::unexpected(r.error());
            if (Result<void> r = transaction.commit(); !r)
                return tl::unexpected(r.error());
            return inserted;
        }();
        if (!id) {
            started.set_value(id);
            return;
        }
        std::vector<motion::NodeId> allowed;
        for (const SessionNode& node : session.nodes)
            allowed.push_back(node.nodeId);
        const std::lock_guard lock(mutex);
        unknownNodes.setAllowed(allowed);
        sessionId = *id;
        state = State::Recording;
        started.set_value(id);
    }

    const auto interval = std::chrono::milliseconds(std::max(1, options.commitIntervalMs));
    auto deadline = std::chrono::steady_clock::now() + interval;
    while (true) {
        Batch batch;
        bool stopping = false;
        bool finishing = false;
        std::uint64_t flushTarget = 0;
        {
            std::unique_lock lock(mutex);
            wake.wait_until(lock, deadline, [&] {
                return stopRequested || pending.samples.size() >= kEarlyCommitSamples ||
                       flushRequested > flushServed;
            });
            std::swap(batch, pending);
            stopping = stopRequested;
            finishing = finishRequested;
            flushTarget = flushRequested;
        }
        deadline = std::chrono::steady_clock::now() + interval;
        if (!batch.empty() || finishing) {
            if (Result<void> r = commit(connection, batch, finishing); !r) {
                fail(&connection,
                     makeError(r.error().code,
                               REHAB_TR_NOOP("rehab::storage", "Recording stopped: %1 What was "
                                                               "recorded until then is kept."),
                               r.error()));
                return;
            }
            Q_EMIT q->batchCommitted(stats.committedSamples, lastTimeS);
        }
        {
            const std::lock_guard lock(mutex);
            flushServed = flushTarget;
            if (stopping)
                state = finishing ? State::Finished : State::Failed;
        }
        progress.notify_all();
        if (stopping) {
            if (!finishing) {
                // Stopped without finish(): keep the data, say the session is incomplete.
                (void)detail::markInterrupted(connection, sessionId);
                const std::lock_guard lock(mutex);
                error = makeError(ErrorCode::Cancelled,
                                  REHAB_TR_NOOP("rehab::storage", "The recording was stopped "
                                                                  "before it was finished."));
            }
            return;
        }
    }
}

RecordingWriter::RecordingWriter(ConnectionSettings settings, RecordingWriterOptions options,
                                 QObject* parent)
    : QObject(parent)
    , m_impl(std::make_unique<Impl>(this, std::move(settings), options)) {}

RecordingWriter::~RecordingWriter() {
    if (m_impl->thread != nullptr) {
        {
            const std::lock_guard lock(m_impl->mutex);
            m_impl->stopRequested = true;
        }
        m_impl->wake.notify_all();
        m_impl->thread->wait();
        delete m_impl->thread;
    }
}

Result<std::int64_t> RecordingWriter::start(const SessionRecord& session) {
    if (m_impl->thread != nullptr)
        return fail(ErrorCode::Busy, REHAB_TR_NOOP("rehab::storage", "This recording writer has "
                                                                     "already been started."));
    if (Result<void> r = detail::validateSession(session); !r)
        return tl::unexpected(r.error());
    std::promise<Result<std::int64_t>> started;
    std::future<Result<std::int64_t>> result = started.get_future();
    m_impl->thread = QThread::create([this, session, &started] { m_impl->run(session, started); });
    m_impl->thread->setObjectName(u"storage"_s);
    m_impl->thread->start();
    // The promise is set before run() touches anything else of the caller's.
    Result<std::int64_t> id = result.get();
    if (!id) {
        m_impl->thread->wait();
        const std::lock_guard lock(m_impl->mutex);
        m_impl->state = State::Failed;
        m_impl->error = id.error();
    }
    return id;
}

void RecordingWriter::addSamples(const std::vector<motion::NodeSample>& batch) {
    bool full = false;
    {
        const std::lock_guard lock(m_impl->mutex);
        if (m_impl->state != State::Recording || m_impl->stopRequested)
            return;
        const std::size_t before = m_impl->pending.samples.size();
        for (const motion::NodeSample& sample : batch) {
            if (m_impl->unknownNodes.isAllowed(sample.nodeId))
                m_impl->pending.samples.push_back(sample);
            else
                (void)m_impl->unknownNodes.note(sample.nodeId);
        }
        // Wake the writer once, as the queue reaches the size it commits at.
        full =
            before < kEarlyCommitSamples && m_impl->pending.samples.size() >= kEarlyCommitSamples;
    }
    if (full) {
        m_impl->wake.notify_all();
    }
}

UnknownNodeTally RecordingWriter::unknownNodes() const {
    const std::lock_guard lock(m_impl->mutex);
    return m_impl->unknownNodes;
}

void RecordingWriter::addAngleFrames(const std::vector<AngleFrame>& frames) {
    const std::lock_guard lock(m_impl->mutex);
    if (m_impl->state != State::Recording || m_impl->stopRequested)
        return;
    m_impl->pending.angles.insert(m_impl->pending.angles.end(), frames.begin(), frames.end());
}

void RecordingWriter::addMarker(double timeS, const QString& label) {
    const std::lock_guard lock(m_impl->mutex);
    if (m_impl->state != State::Recording || m_impl->stopRequested)
        return;
    m_impl->pending.markers.push_back({timeS, label});
}

Result<void> RecordingWriter::flush() {
    std::unique_lock lock(m_impl->mutex);
    if (m_impl->state == State::Failed)
        return tl::unexpected(*m_impl->error);
    if (m_impl->state != State::Recording)
        return fail(ErrorCode::InvalidInput,
                    REHAB_TR_NOOP("rehab::storage", "The recording writer is not recording."));
    const std::uint64_t ticket = ++m_impl->flushRequested;
    m_impl->wake.notify_all();
    m_impl->progress.wait(
        lock, [&] { return m_impl->flushServed >= ticket || m_impl->state != State::Recording; });
    if (m_impl->state == State::Failed)
        return tl::unexpected(*m_impl->error);
    return {};
}

Result<void> RecordingWriter::finish(double durationS, const std::vector<AngleSummary>& ranges) {
    {
        const std::lock_guard lock(m_impl->mutex);
        if (m_impl->state == State::Failed)
            return tl::unexpected(*m_impl->error);
        if (m_impl->state != State::Recording)
            return fail(ErrorCode::InvalidInput,
                        REHAB_TR_NOOP("rehab::storage", "The recording writer is not recording."));
        m_impl->finishRequested = true;
        m_impl->stopRequested = true;
        m_impl->finishDurationS = durationS;
        m_impl->finishRanges = ranges;
    }
    m_impl->wake.notify_all();
    m_impl->thread->wait();
    const std::lock_guard lock(m_impl->mutex);
    if (m_impl->state == State::Failed)
        return tl::unexpected(*m_impl->error);
    return {};
}

void RecordingWriter::setProtocolSteps(std::vector<ProtocolStep> steps) {
    const std::lock_guard lock(m_impl->mutex);
    m_impl->finishProtocol = std::move(steps);
}

void RecordingWriter::setHeadingAnchors(std::vector<HeadingAnchorRecord> anchors) {
    const std::lock_guard lock(m_impl->mutex);
    m_impl->finishAnchors = std::move(anchors);
}

const ConnectionSettings& RecordingWriter::connectionSettings() const {
    return m_impl->settings;
}

RecordingWriter::State RecordingWriter::state() const {
    const std::lock_guard lock(m_impl->mutex);
    return m_impl->state;
}

std::int64_t RecordingWriter::sessionId() const {
    const std::lock_guard lock(m_impl->mutex);
    return m_impl->sessionId;
}

RecordingWriterStats RecordingWriter::stats() const {
    const std::lock_guard lock(m_impl->mutex);
    return m_impl->stats;
}

QString RecordingWriter::errorMessage() const {
    const std::lock_guard lock(m_impl->mutex);
    return m_impl->error ? QString::fromStdString(m_impl->error->message) : QString();
}

std::optional<Error> RecordingWriter::error() const {
    const std::lock_guard lock(m_impl->mutex);
    return m_impl->error;
}

} // namespace rehab::storage
