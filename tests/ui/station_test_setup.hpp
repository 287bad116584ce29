#pragma once
// What the whole-window station tests share: settings and data in a test folder, the simulated
// robot found beside the station, and the options a test's Station is made with.
#include "station.hpp"
#include "test_data.hpp"

#include <QCoreApplication>
#include <QStandardPaths>
#include <QTemporaryDir>

namespace parkbot::test {

/// Call from initTestCase: test-mode settings under appName; the demo's parkbot-onboard.
inline void prepareStationTest(const QString& appName)
{
    QStandardPaths::setTestModeEnabled(true); // settings and data in a test folder
    QCoreApplication::setOrganizationName(QStringLiteral("ParkbotTest"));
    QCoreApplication::setApplicationName(appName);
    // The demo finds the simulated robot beside the station; a test runs from tests/.
    qputenv("PARKBOT_ONBOARD", binary(QStringLiteral("parkbot-onboard")).toLocal8Bit());
}

/// A station recording into records.sqlite in dir.
inline station::StationOptions stationOptions(const QTemporaryDir& dir)
{
    station::StationOptions o;
    o.databasePath = dir.filePath(QStringLiteral("records.sqlite"));
    return o;
}

/// parkbot-station --demo at 20x recording into dbName in dir.
inline station::StationOptions demoStationOptions(const QTemporaryDir& dir, const QString& dbName)
{
    station::StationOptions o = stationOptions(dir);
    o.databasePath = dir.filePath(dbName);
    o.demo = true;
    o.demoSpeedUp = 20;
    return o;
}

} // namespace parkbot::test
