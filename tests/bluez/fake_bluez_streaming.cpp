// rehab-fake-bluez: streaming the simulator's samples as notifications (with loss, reordering
// and delay), and org.rehabmotion.FakeBluez1, what a test steers.
#include "fake_bluez.h"

namespace rehab::fakebluez {

void FakeBluez::tick() {
    const double nowS = elapsedS();
    for (auto& peripheral : m_peripherals) {
        Peripheral& p = *peripheral;
        if (p.kind == Kind::Unknown) {
            continue;
        }
        if (p.refuseUntilMs >= 0 && p.refuseUntilMs <= nowMs()) {
            p.refuseUntilMs = -1;
            if (p.removeWhileAway && m_discovering) {
                advertise(p); // back in range while the workstation scans
            }
        }
        const double periodS = 1.0 / std::max<double>(p.info.rateHz, 1.0);
        if (p.nextSampleS < nowS - 1.0) {
            // the counters keep running while nobody listens
            const auto skipped = static_cast<std::uint64_t>((nowS - p.nextSampleS) / periodS);
            p.sequence = static_cast<std::uint16_t>(p.sequence + skipped);
            p.nextSampleS += static_cast<double>(skipped) * periodS;
        }
        while (p.nextSampleS <= nowS) {
            const double t = p.nextSampleS;
            p.nextSampleS += periodS;
            const std::uint16_t sequence = p.sequence++;
            if (!(p.connected && p.streaming && p.notifying)) {
                continue;
            }
            emitSample(p, t, sequence);
        }
    }
    const std::int64_t nowUs = m_clock.nsecsElapsed() / 1000;
    while (!m_delayed.empty() && m_delayed.front().dueUs <= nowUs) {
        const Pending d = m_delayed.front();
        m_delayed.pop_front();
        emitValue(d.charPath, d.value);
        ++d.peripheral->notificationsSent;
    }
}

void FakeBluez::emitSample(Peripheral& p, double t, std::uint16_t sequence) {
    const rehab::motion::ImuSample reading = m_simulator.exactReading(p.segment, t);
    if (p.kind == Kind::WitMotion) {
        std::array<std::int16_t, 9> counts{};
        for (int i = 0; i < 3; ++i) {
            counts[static_cast<std::size_t>(i)] =
                saturate(reading.accMPerS2[i] / kStandardGravity / 16.0 * 32768.0);
            counts[static_cast<std::size_t>(3 + i)] =
                saturate(reading.gyrRadPerS[i] * kRadToDeg / 2000.0 * 32768.0);
            p.witMag[static_cast<std::size_t>(i)] = saturate(reading.magMicroT[i] / 0.1);
        }
        ++p.samplesSent;
        sendNotification(p, p.streamPath(), bytesOf(witmotion::encodeDataFrame(counts)));
        return;
    }
    if (p.kind == Kind::MovellaDot) {
        const auto timestampUs = static_cast<std::uint32_t>(
            static_cast<std::uint64_t>(std::llround(p.clockOffsetUs + t * 1e6)) & 0xFFFFFFFFULL);
        ++p.samplesSent;
        p.lastSentS = t;
        sendNotification(p, p.streamPath(),
                         rehab::fake_dot::rateQuantitiesWithMag(timestampUs, reading));
        return;
    }
    protocol::RawSample raw = protocol::fromImuSample(reading, p.info);
    raw.nodeId = p.info.nodeId;
    raw.sequence = sequence;
    if (m_options.monotonicTimestamps) {
        // steady clock, the one QElapsedTimer uses on Linux
        timespec ts{};
        clock_gettime(CLOCK_MONOTONIC, &ts);
        const auto us = static_cast<std::uint64_t>(ts.tv_sec) * 1000000ULL +
                        static_cast<std::uint64_t>(ts.tv_nsec / 1000);
        raw.timestampUs = static_cast<std::uint32_t>(us & 0xFFFFFFFFULL);
    } else {
        raw.timestampUs = static_cast<std::uint32_t>(
            static_cast<std::uint64_t>(std::llround(p.clockOffsetUs + t * 1e6)) & 0xFFFFFFFFULL);
    }
    if (p.batteryPercent < 10) {
        raw.status |= protocol::kStatusLowBattery;
    }
    const std::array<protocol::RawSample, 1> samples{raw};
    const auto frame = protocol::encodeFrame(protocol::FrameType::Sensor, samples);
    ++p.samplesSent;
    for (const auto& fragment :
         protocol::fragmentFrame(frame, m_options.attMtu, p.fragmentCounter)) {
        sendNotification(p, p.streamPath(), bytesOf(fragment));
    }
}

void FakeBluez::sendNotification(Peripheral& p, const QString& charPath, const QByteArray& value) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    if (m_lossFraction > 0.0 && unit(m_rng) < m_lossFraction) {
        ++p.notificationsLost;
        return;
    }
    if (m_reorderFraction > 0.0) {
        auto held = m_heldBack.find(&p);
        if (held != m_heldBack.end()) {
            // the held-back one follows this one
            const QByteArray earlier = held->second;
            m_heldBack.erase(held);
            queue(p, charPath, value);
            queue(p, charPath, earlier);
            return;
        }
        if (unit(m_rng) < m_reorderFraction) {
            m_heldBack[&p] = value;
            return;
        }
    }
    queue(p, charPath, value);
}

void FakeBluez::queue(Peripheral& p, const QString& charPath, const QByteArray& value) {
    if (m_delayMs <= 0) {
        emitValue(charPath, value);
        ++p.notificationsSent;
        return;
    }
    m_delayed.push_back(
        {m_clock.nsecsElapsed() / 1000 + std::int64_t{m_delayMs} * 1000, charPath, value, &p});
}

void FakeBluez::emitValue(const QString& charPath, const QByteArray& value) {
    m_objects[charPath][kCharIface][QStringLiteral("Value")] = value;
    emitChanged(charPath, kCharIface, {{QStringLiteral("Value"), value}});
}

QDBusMessage FakeBluez::handleControl(const QDBusMessage& m) {
    const QString member = m.member();
    const auto args = m.arguments();
    const auto argString = [&](int i) {
        return args.size() > i ? args.at(i).toString() : QString();
    };
    if (member == QStringLiteral("DropNode") && args.size() >= 3) {
        // (s address, u durationMs, b removeDevice)
        Peripheral* p = byAddress(argString(0));
        if (p == nullptr) {
            return m.createErrorReply(QStringLiteral("org.rehabmotion.Error.NoSuchNode"),
                                      argString(0));
        }
        p->refuseUntilMs = nowMs() + args.at(1).toUInt();
        p->removeWhileAway = args.at(2).toBool();
        disconnectPeripheral(*p);
        if (p->removeWhileAway && p->present) {
            p->present = false;
            removeObjects(p->path);
        }
        return m.createReply();
    }
    if (member == QStringLiteral("SetImpairments") && args.size() >= 3) {
        // (d lossFraction, d reorderFraction, u delayMs)
        // what was held back goes out now, so that nothing is lost that is not counted
        for (auto& [peripheral, value] : m_heldBack) {
            queue(*peripheral, peripheral->streamPath(), value);
        }
        m_heldBack.clear();
        m_lossFraction = std::clamp(args.at(0).toDouble(), 0.0, 1.0);
        m_reorderFraction = std::clamp(args.at(1).toDouble(), 0.0, 1.0);
        m_delayMs = static_cast<int>(args.at(2).toUInt());
        return m.createReply();
    }
    if (member == QStringLiteral("SetBattery") && args.size() >= 2) {
        Peripheral* p = byAddress(argString(0));
        if (p == nullptr) {
            return m.createErrorReply(QStringLiteral("org.rehabmotion.Error.NoSuchNode"),
                                      argString(0));
        }
        p->batteryPercent = static_cast<std::uint8_t>(std::min(args.at(1).toUInt(), 100U));
        if (p->connected) {
            emitValue(p->batteryPath(),
                      p->kind == Kind::MovellaDot
                          ? rehab::fake_dot::batteryValue(p->dot, p->batteryPercent)
                          : QByteArray(1, static_cast<char>(p->batteryPercent)));
        }
        return m.createReply();
    }
    if (member == QStringLiteral("SetPowered") && !args.isEmpty()) {
        setPowered(args.at(0).toBool());
        return m.createReply();
    }
    if (member == QStringLiteral("Stats") && !args.isEmpty()) {
        // -> (t samplesSent, t notificationsSent, t notificationsLost, u connects)
        Peripheral* p = byAddress(argString(0));
        if (p == nullptr) {
            return m.createErrorReply(QStringLiteral("org.rehabmotion.Error.NoSuchNode"),
                                      argString(0));
        }
        QDBusMessage reply = m.createReply();
        reply << QVariant::fromValue(quint64(p->samplesSent))
              << QVariant::fromValue(quint64(p->notificationsSent))
              << QVariant::fromValue(quint64(p->notificationsLost))
              << QVariant::fromValue(quint32(p->connects));
        return reply;
    }
    if (member == QStringLiteral("Truth") && !args.isEmpty()) {
        // -> (t samplesSent, d qw, d qx, d qy, d qz): the true q_WorldFromSensor of the
        // device's latest sample, from the simulator's pose (no sensor reading involved)
        Peripheral* p = byAddress(argString(0));
        if (p == nullptr || p->lastSentS < 0.0) {
            return m.createErrorReply(QStringLiteral("org.rehabmotion.Error.NoSuchNode"),
                                      argString(0));
        }
        const auto q =
            m_simulator.poseAt(p->lastSentS).qWorldFromSegment[rehab::motion::index(p->segment)] *
            m_simulator.params().qSegmentFromSensor[rehab::motion::index(p->segment)];
        QDBusMessage reply = m.createReply();
        reply << QVariant::fromValue(quint64(p->samplesSent)) << q.w() << q.x() << q.y() << q.z();
        return reply;
    }
    if (member == QStringLiteral("Quit")) {
        QTimer::singleShot(0, qApp, &QCoreApplication::quit);
        return m.createReply();
    }
    return m.createErrorReply(QStringLiteral("org.freedesktop.DBus.Error.UnknownMethod"), member);
}

} // namespace rehab::fakebluez
