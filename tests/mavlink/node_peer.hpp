#pragma once
// Runs tools/mavlink scripts under node (the reference MAVLink peer node-mavlink) as a real
// subprocess. Fails the current test with a clear message when node or the npm packages
// (scripts/bootstrap installs them into tools/node_modules) are missing.

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <nlohmann/json.hpp>

#include <vector>

namespace parkbot::test {

/// Runs `node tools/mavlink/SCRIPT ARGS...` with stdin; returns stdout, or fails the test
/// (QTest::qFail) and returns an empty result on a non-zero exit or a timeout.
QByteArray runNodeScript(const QString& script, const QStringList& args, const QByteArray& stdinData = {},
                         int timeout_ms = 30000, bool* ok = nullptr);

/// One JSON object per non-empty line.
std::vector<nlohmann::json> jsonLines(const QByteArray& text);

} // namespace parkbot::test
