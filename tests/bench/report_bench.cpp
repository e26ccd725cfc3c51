// The PDF report of a 30-minute session (100 Hz, stored through the RecordingWriter as the
// workstation stores it): reading its data from the database, laying it out and writing the PDF,
// for one session and for a comparison of two. The target: under 5 s.
// Figures: docs/performance.md ("Reports"), from
//   build/ci/tests/bench/rehab_report_bench --benchmark_min_time=1
#include "rehab/reporting/report_document.h"
#include "rehab/session/report_data.h"
#include "report_fixture.h"

#include <QGuiApplication>
#include <QTemporaryDir>
#include <benchmark/benchmark.h>
#include <cstdio>

namespace {

using namespace rehab;

constexpr double kSessionS = 30.0 * 60.0;

struct Stored {
    QTemporaryDir dir;
    std::unique_ptr<storage::Database> database;
    std::int64_t before = 0;
    std::int64_t after = 0;
};

// Built once: storing two 30-minute sessions takes longer than making their report.
Stored& stored() {
    static Stored s = [] {
        Stored r;
        auto db = storage::Database::open(r.dir.filePath(QStringLiteral("bench.sqlite")));
        if (!db) {
            std::fprintf(stderr, "%s\n", db.error().message.c_str());
            std::abort();
        }
        r.database = std::move(*db);
        const auto patient = r.database->patients().add(testing::fixturePatient());
        testing::FixtureSession session;
        session.durationS = kSessionS;
        session.rateHz = 100.0;
        session.startedAtUtc = QDateTime(QDate(2026, 10, 1), QTime(9, 0), Qt::UTC);
        session.angles = testing::fixtureAngles(1.0);
        for (int i = 0; i < 30; ++i)
            session.markers.emplace_back(60.0 * i + 5.0, QStringLiteral("minute %1").arg(i));
        const auto before = testing::storeFixtureSession(*r.database, *patient, session);
        session.startedAtUtc = session.startedAtUtc.addDays(28);
        session.angles = testing::fixtureAngles(1.2);
        const auto after = testing::storeFixtureSession(*r.database, *patient, session);
        if (!before || !after) {
            std::fprintf(stderr, "could not store the sessions\n");
            std::abort();
        }
        r.before = *before;
        r.after = *after;
        return r;
    }();
    return s;
}

void report(benchmark::State& state, bool comparison) {
    Stored& s = stored();
    session::ReportRequest request;
    request.sessionId = s.after;
    if (comparison)
        request.compareSessionId = s.before;
    reporting::ReportOptions options;
    options.softwareVersion = QStringLiteral("bench");
    const QString pdf = s.dir.filePath(QStringLiteral("report.pdf"));
    int pages = 0;
    for (auto _ : state) {
        const auto content = session::assembleReportContent(*s.database, request);
        if (!content) {
            state.SkipWithError(content.error().message.c_str());
            return;
        }
        const reporting::ReportDocument document(*content, options);
        pages = document.pageCount();
        if (!document.writePdf(pdf)) {
            state.SkipWithError("could not write the PDF");
            return;
        }
    }
    state.counters["pages"] = pages;
    state.counters["session_min"] = kSessionS / 60.0;
}

void BM_Report30MinSession(benchmark::State& state) {
    report(state, false);
}
void BM_ReportComparisonOfTwo30MinSessions(benchmark::State& state) {
    report(state, true);
}
BENCHMARK(BM_Report30MinSession)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ReportComparisonOfTwo30MinSessions)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

int main(int argc, char** argv) {
    // Fonts need a QGuiApplication; the offscreen platform needs no display.
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
