#include "test_data.hpp"

#include <QDir>
#include <QFileInfo>
#include <QTest>

namespace parkbot::test {
namespace {

QString fromEnv(const char* variable, const QString& relativePath)
{
    const QString base = qEnvironmentVariable(variable);
    if (base.isEmpty()) {
        QTest::qFail(qPrintable(QStringLiteral("%1 is not set (run the test through CTest)").arg(variable)),
                     __FILE__, __LINE__);
        return {};
    }
    const QString path = QDir(base).absoluteFilePath(relativePath);
    if (!QFileInfo::exists(path)) {
        QTest::qFail(qPrintable(QStringLiteral("required file is missing: %1").arg(path)), __FILE__, __LINE__);
        return {};
    }
    return path;
}

} // namespace

QString sharedData(const QString& relativePath) { return fromEnv("PARKBOT_SHARED_DATA", relativePath); }
QString binary(const QString& name) { return fromEnv("PARKBOT_BIN_DIR", name); }
QString sourceFile(const QString& relativePath) { return fromEnv("PARKBOT_SOURCE_DIR", relativePath); }

} // namespace parkbot::test
