// Node calibrations as JSON rows keyed by the node's key, newest first.
#include "rehab/storage/calibration_repository.h"

#include "calibration_json.h"
#include "session_store.h"
#include "store_context.h"

#include <QDateTime>

using namespace Qt::StringLiterals;

namespace rehab::storage {

using detail::failWith;
using detail::SqlConnection;
using detail::sqlInteger;

Result<std::int64_t> CalibrationRepository::add(const motion::SensorCalibration& calibration) {
    const QString nodeKey = QString::fromStdString(calibration.nodeKey).trimmed();
    if (nodeKey.isEmpty())
        return failWith(u"A node calibration needs the node's key."_s);
    return m_context.connection.insertReturningId(
        u"store the calibration of node %1"_s.arg(nodeKey),
        u"INSERT INTO node_calibrations (node_key, calibrated_at_unix_ms, stored_at_utc, data) "
        u"VALUES (?, ?, ?, ?)"_s,
        {nodeKey, sqlInteger(calibration.calibratedAtUnixMs),
         detail::utcText(QDateTime::currentDateTimeUtc()), detail::calibrationToJson(calibration)});
}

namespace {

Result<std::vector<StoredCalibration>> readCalibrations(const SqlConnection& connection,
                                                        const QString& where,
                                                        const QVariantList& values,
                                                        const QString& limit) {
    Result<QSqlQuery> query = connection.run(
        u"read node calibrations"_s,
        u"SELECT id, node_key, calibrated_at_unix_ms, stored_at_utc, data FROM node_calibrations "
        u"WHERE "_s +
            where + u" ORDER BY calibrated_at_unix_ms DESC, id DESC"_s + limit,
        values);
    if (!query)
        return tl::unexpected(query.error());
    std::vector<StoredCalibration> result;
    while (query->next()) {
        StoredCalibration stored;
        stored.id = query->value(0).toLongLong();
        stored.calibration.nodeKey = query->value(1).toString().toStdString();
        stored.calibration.calibratedAtUnixMs = query->value(2).toLongLong();
        stored.storedAtUtc = detail::utcFromText(query->value(3).toString());
        if (Result<void> r =
                detail::calibrationFromJson(query->value(4).toString(), stored.calibration);
            !r)
            return tl::unexpected(r.error());
        result.push_back(std::move(stored));
    }
    return result;
}

} // namespace

Result<std::optional<StoredCalibration>> CalibrationRepository::latest(const QString& nodeKey) {
    Result<std::vector<StoredCalibration>> found = readCalibrations(
        m_context.connection, u"node_key = ?"_s, {nodeKey.trimmed()}, u" LIMIT 1"_s);
    if (!found)
        return tl::unexpected(found.error());
    if (found->empty())
        return std::optional<StoredCalibration>();
    return std::optional<StoredCalibration>(std::move(found->front()));
}

Result<std::vector<StoredCalibration>> CalibrationRepository::history(const QString& nodeKey) {
    return readCalibrations(m_context.connection, u"node_key = ?"_s, {nodeKey.trimmed()},
                            QString());
}

Result<StoredCalibration> CalibrationRepository::get(std::int64_t calibrationId) {
    Result<std::vector<StoredCalibration>> found =
        readCalibrations(m_context.connection, u"id = ?"_s, {sqlInteger(calibrationId)}, QString());
    if (!found)
        return tl::unexpected(found.error());
    if (found->empty())
        return failWith(u"There is no node calibration with the id %1."_s.arg(calibrationId));
    return std::move(found->front());
}

} // namespace rehab::storage
