#include "node_peer.hpp"

#include "test_data.hpp"

#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QTest>

namespace parkbot::test {

QByteArray runNodeScript(const QString& script, const QStringList& args, const QByteArray& stdinData, int timeout_ms,
                         bool* ok)
{
    if (ok)
        *ok = false;
    const QString path = sourceFile(QStringLiteral("tools/mavlink/") + script);
    if (path.isEmpty())
        return {};
    const QString modules = sourceFile(QStringLiteral("tools/node_modules/node-mavlink/package.json"));
    if (modules.isEmpty()) {
        QTest::qFail("node-mavlink is not installed in tools/node_modules: run scripts/bootstrap", __FILE__, __LINE__);
        return {};
    }
    QProcess node;
    node.setWorkingDirectory(QFileInfo(path).absolutePath());
    node.start(QStringLiteral("node"), QStringList{path} + args);
    if (!node.waitForStarted(10000)) {
        QTest::qFail("cannot start node (is nodejs installed? run scripts/bootstrap)", __FILE__, __LINE__);
        return {};
    }
    node.write(stdinData);
    node.closeWriteChannel();
    if (!node.waitForFinished(timeout_ms)) {
        node.kill();
        node.waitForFinished(2000);
        QTest::qFail(qPrintable(QStringLiteral("node %1 timed out").arg(script)), __FILE__, __LINE__);
        return {};
    }
    const QByteArray out = node.readAllStandardOutput();
    if (node.exitStatus() != QProcess::NormalExit || node.exitCode() != 0) {
        QTest::qFail(qPrintable(QStringLiteral("node %1 %2 failed (%3): %4")
                                    .arg(script, args.join(QLatin1Char(' ')))
                                    .arg(node.exitCode())
                                    .arg(QString::fromUtf8(node.readAllStandardError()))),
                     __FILE__, __LINE__);
        return {};
    }
    if (ok)
        *ok = true;
    return out;
}

std::vector<nlohmann::json> jsonLines(const QByteArray& text)
{
    std::vector<nlohmann::json> out;
    for (const QByteArray& line : text.split('\n')) {
        if (line.trimmed().isEmpty())
            continue;
        out.push_back(nlohmann::json::parse(line.toStdString()));
    }
    return out;
}

} // namespace parkbot::test
