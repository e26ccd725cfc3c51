// SensorCalibration <-> JSON. Doubles survive exactly: Qt writes the shortest text that reads back
// to the same double.
#include "calibration_json.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>

using namespace Qt::StringLiterals;

namespace rehab::storage::detail {
namespace {

QJsonArray vectorToJson(const Eigen::Vector3d& v) {
    return QJsonArray{v.x(), v.y(), v.z()};
}

/// Row-major, 9 numbers.
QJsonArray matrixToJson(const Eigen::Matrix3d& m) {
    QJsonArray out;
    for (int row = 0; row < 3; ++row)
        for (int column = 0; column < 3; ++column)
            out.append(m(row, column));
    return out;
}

bool vectorFromJson(const QJsonValue& value, Eigen::Vector3d& v) {
    const QJsonArray a = value.toArray();
    if (a.size() != 3)
        return false;
    for (int i = 0; i < 3; ++i) {
        if (!a[i].isDouble())
            return false;
        v[i] = a[i].toDouble();
    }
    return true;
}

bool matrixFromJson(const QJsonValue& value, Eigen::Matrix3d& m) {
    const QJsonArray a = value.toArray();
    if (a.size() != 9)
        return false;
    for (int i = 0; i < 9; ++i) {
        if (!a[i].isDouble())
            return false;
        m(i / 3, i % 3) = a[i].toDouble();
    }
    return true;
}

} // namespace

QString calibrationToJson(const motion::SensorCalibration& c) {
    QJsonObject gyro{
        {u"estimated"_s, c.gyro.estimated},
        {u"bias_rad_per_s"_s, vectorToJson(c.gyro.biasRadPerS)},
        {u"rest_duration_s"_s, c.gyro.restDurationS},
        {u"residual_std_rad_per_s"_s, vectorToJson(c.gyro.residualStdRadPerS)},
    };
    QJsonObject acc{
        {u"fitted"_s, c.acc.fitted},
        {u"offset_m_per_s2"_s, vectorToJson(c.acc.offsetMPerS2)},
        {u"scale"_s, matrixToJson(c.acc.scale)},
        {u"static_pose_count"_s, c.acc.staticPoseCount},
        {u"residual_m_per_s2"_s, c.acc.residualMPerS2},
    };
    QJsonObject mag{
        {u"fitted"_s, c.mag.fitted},
        {u"hard_iron_micro_t"_s, vectorToJson(c.mag.hardIronMicroT)},
        {u"soft_iron"_s, matrixToJson(c.mag.softIron)},
        {u"field_strength_micro_t"_s, c.mag.fieldStrengthMicroT},
        {u"residual_percent"_s, c.mag.residualPercent},
        {u"coverage_fraction"_s, c.mag.coverageFraction},
        {u"condition_number"_s, c.mag.conditionNumber},
        {u"sample_count"_s, c.mag.sampleCount},
    };
    const QJsonObject root{{u"format"_s, 1}, {u"gyro"_s, gyro}, {u"acc"_s, acc}, {u"mag"_s, mag}};
    return QString::fromUtf8(QJsonDocument(root).toJson(QJsonDocument::Compact));
}

Result<void> calibrationFromJson(const QString& json, motion::SensorCalibration& c) {
    QJsonParseError error{};
    const QJsonDocument document = QJsonDocument::fromJson(json.toUtf8(), &error);
    if (error.error != QJsonParseError::NoError || !document.isObject())
        return fail("A stored node calibration is not valid JSON: " +
                    error.errorString().toStdString());
    const QJsonObject root = document.object();
    if (root.value(u"format"_s).toInt() != 1)
        return fail("A stored node calibration has an unknown format; it may come from a newer "
                    "version.");
    const QJsonObject gyro = root.value(u"gyro"_s).toObject();
    const QJsonObject acc = root.value(u"acc"_s).toObject();
    const QJsonObject mag = root.value(u"mag"_s).toObject();
    c.gyro.estimated = gyro.value(u"estimated"_s).toBool();
    c.gyro.restDurationS = gyro.value(u"rest_duration_s"_s).toDouble();
    c.acc.fitted = acc.value(u"fitted"_s).toBool();
    c.acc.staticPoseCount = acc.value(u"static_pose_count"_s).toInt();
    c.acc.residualMPerS2 = acc.value(u"residual_m_per_s2"_s).toDouble();
    c.mag.fitted = mag.value(u"fitted"_s).toBool();
    c.mag.fieldStrengthMicroT = mag.value(u"field_strength_micro_t"_s).toDouble();
    c.mag.residualPercent = mag.value(u"residual_percent"_s).toDouble();
    c.mag.coverageFraction = mag.value(u"coverage_fraction"_s).toDouble();
    c.mag.conditionNumber = mag.value(u"condition_number"_s).toDouble();
    c.mag.sampleCount = mag.value(u"sample_count"_s).toInt();
    const bool ok =
        vectorFromJson(gyro.value(u"bias_rad_per_s"_s), c.gyro.biasRadPerS) &&
        vectorFromJson(gyro.value(u"residual_std_rad_per_s"_s), c.gyro.residualStdRadPerS) &&
        vectorFromJson(acc.value(u"offset_m_per_s2"_s), c.acc.offsetMPerS2) &&
        matrixFromJson(acc.value(u"scale"_s), c.acc.scale) &&
        vectorFromJson(mag.value(u"hard_iron_micro_t"_s), c.mag.hardIronMicroT) &&
        matrixFromJson(mag.value(u"soft_iron"_s), c.mag.softIron);
    if (!ok)
        return fail("A stored node calibration lacks a vector or matrix or has one of the wrong "
                    "size.");
    return {};
}

} // namespace rehab::storage::detail
