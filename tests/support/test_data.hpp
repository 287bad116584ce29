#pragma once
// Locating the shared real test data and the project's executables from a test.
// A missing file is a failure that names the file, never a silent pass.

#include <QString>

namespace parkbot::test {

/// Absolute path of a file under the shared data folder (PARKBOT_SHARED_DATA), e.g.
/// sharedData("fields/paper-trial-field.geojson"). Fails the current test (QFAIL-like,
/// through QTest::qFail) and returns an empty string when the file does not exist.
QString sharedData(const QString& relativePath);
/// Absolute path of a built executable (PARKBOT_BIN_DIR), e.g. binary("parkbot").
QString binary(const QString& name);
/// Absolute path of a file in the source tree (PARKBOT_SOURCE_DIR).
QString sourceFile(const QString& relativePath);

} // namespace parkbot::test
