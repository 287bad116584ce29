// Dataset capture end to end, against the real parkbot-onboard --sim process over real UDP:
// the station's capture panel (QTest clicks) sets the label, the robot saves its camera frames
// in --capture-dir with their index rows and reports the counts the panel shows; a robot without
// --capture-dir says why; a capture whose folder breaks stops and says so; `parkbot dataset
// capture` (a real subprocess) does the same from the command line.
#include "parkbot/comms/link/udp_transport.hpp"
#include "parkbot/comms/station/capture_controller.hpp"
#include "parkbot/comms/station/live_station.hpp"
#include "parkbot/comms/station/onboard_process.hpp"
#include "parkbot/comms/vehicle/vehicle_session.hpp"
#include "parkbot/ui/live/capture_panel.hpp"
#include "test_data.hpp"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>

using namespace parkbot;
using namespace parkbot::comms::station;
using parkbot::ui::live::CapturePanel;

namespace {

struct Rig {
    LiveStation station;
    CapturePanel panel;
    std::unique_ptr<OnboardProcess> robot;
    QStringList statusTexts;

    explicit Rig(const QStringList& robotArguments)
    {
        panel.attach(&station.capture());
        QObject::connect(&station.connection(), &ConnectionManager::activeVehicleChanged, &panel,
                         [this](comms::vehicle::VehicleSession* v) {
                             if (v)
                                 QObject::connect(v, &comms::vehicle::VehicleSession::statusText, &panel,
                                                  [this](std::uint8_t, const QString& t) { statusTexts << t; });
                         });
        const quint16 port = comms::link::UdpTransport::freeLoopbackPort();
        station.connection().connectTo(QStringLiteral("udp://:%1").arg(port));
        OnboardSimOptions sim;
        sim.fieldPath = test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"));
        sim.exitWhenDone = false;
        sim.speedUp = 1;
        sim.executable = test::binary(QStringLiteral("parkbot-onboard"));
        sim.extraArguments = robotArguments;
        robot = std::make_unique<OnboardProcess>(sim);
        robot->start(port);
        panel.resize(420, 240);
        panel.show();
    }
    ~Rig() { robot->stop(); }
};

/// Rows of DIR/capture.csv after its header: label -> files.
QMap<QString, QStringList> indexRows(const QString& dir)
{
    QFile f(dir + QStringLiteral("/capture.csv"));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    QMap<QString, QStringList> rows;
    const QList<QByteArray> lines = f.readAll().split('\n');
    for (int i = 1; i < lines.size(); ++i) {
        if (lines[i].isEmpty())
            continue;
        const QStringList fields = QString::fromUtf8(lines[i]).split(QLatin1Char(','));
        if (fields.size() == 12)
            rows[fields[1]] << fields[0];
    }
    return rows;
}

} // namespace

class TestCapture : public QObject {
    Q_OBJECT
private slots:
    // Found in an audit: with the robot unheard for 15 s while capturing, the panel read "No
    // capture status from a robot" with Off checked, though the robot went on saving frames
    // (25 before, 138 after). It says what it last saw, and that capturing may go on.
    void regressionUnheardWhileCapturingIsNotShownAsOff()
    {
        CapturePanel panel;
        CaptureStatus capturing;
        capturing.state = CaptureStatus::Capturing;
        capturing.label = 1;
        capturing.trash = 25;
        capturing.every = 1;
        panel.setStatus(capturing);
        QVERIFY(panel.stateText().contains(QStringLiteral("CAPTURING as TRASH")));
        panel.setStatus(CaptureStatus{}); // stale: no report for 3 s
        QVERIFY2(panel.stateText().contains(QStringLiteral("STATUS UNKNOWN")) && panel.stateText().contains(QStringLiteral("TRASH")),
                 qPrintable(panel.stateText()));
        QVERIFY2(panel.countsText().contains(QStringLiteral("25")), qPrintable(panel.countsText()));
        CapturePanel fresh; // never heard: nothing to recall
        fresh.setStatus(CaptureStatus{});
        QCOMPARE(fresh.stateText(), QStringLiteral("No capture status from a robot"));
    }

    void theOperatorCapturesFramesFromThePanel()
    {
        QTemporaryDir tmp;
        const QString dir = tmp.path() + QStringLiteral("/capture");
        Rig rig({QStringLiteral("--capture-dir"), dir});
        CapturePanel& panel = rig.panel;
        QVERIFY(panel.stateText().contains(QStringLiteral("No capture status")));
        QVERIFY(!panel.labelButton(QStringLiteral("trash"))->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(panel.stateText().startsWith(QStringLiteral("Ready")), 15000);
        QVERIFY(panel.labelButton(QStringLiteral("trash"))->isEnabled());
        QVERIFY(panel.labelButton(QStringLiteral("off"))->isChecked());
        QVERIFY2(panel.countsText().startsWith(QStringLiteral("Trash: 0 frames · No trash: 0 frames")), qPrintable(panel.countsText()));

        // The robot stands still here: the operator keeps every frame (by default one in 2 s).
        QCOMPARE(panel.stillBox()->value(), 2.0);
        panel.stillBox()->setValue(0.0);
        QTRY_VERIFY_WITH_TIMEOUT(panel.outcomeText().contains(QStringLiteral("capture standing still: every frame")), 5000);
        QCOMPARE(panel.stillBox()->text(), QStringLiteral("every frame"));
        // Trash, then no-trash, then off: each label's frames in its folder, the counts on the panel.
        QTest::mouseClick(panel.labelButton(QStringLiteral("trash")), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(panel.stateText() == QStringLiteral("CAPTURING as TRASH"), 5000);
        QVERIFY(panel.outcomeText().contains(QStringLiteral("capture label: trash")));
        QTRY_VERIFY_WITH_TIMEOUT(rig.station.capture().status().trash >= 8, 10000);
        QTest::mouseClick(panel.labelButton(QStringLiteral("no-trash")), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(panel.stateText() == QStringLiteral("CAPTURING as NO TRASH"), 5000);
        // One frame in 2 from now: twice the rate of the default 1 in 4.
        panel.everyBox()->setValue(2);
        QTRY_COMPARE_WITH_TIMEOUT(rig.station.capture().status().every, 2, 5000);
        QTRY_VERIFY_WITH_TIMEOUT(rig.station.capture().status().noTrash >= 10, 10000);
        // scripts/screenshot: the panel mid-capture for docs/images (under a real X server).
        if (const QString shots = qEnvironmentVariable("PARKBOT_SCREENSHOT_DIR"); !shots.isEmpty())
            QVERIFY(panel.grab().save(shots + QStringLiteral("/station-capture.png")));
        QTest::mouseClick(panel.labelButton(QStringLiteral("off")), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(panel.stateText().startsWith(QStringLiteral("Ready")), 5000);
        QVERIFY(panel.labelButton(QStringLiteral("off"))->isChecked());
        QTest::qWait(1500); // nothing more is saved, and the last report has the final counts
        const CaptureStatus s = rig.station.capture().status();
        QVERIFY2(panel.countsText().startsWith(QStringLiteral("Trash: %1 frames · No trash: %2 frames").arg(s.trash).arg(s.noTrash)),
                 qPrintable(panel.countsText()));
        QCOMPARE(s.dropped, 0u);
        QVERIFY(s.free_mb > 0);
        QVERIFY(rig.statusTexts.contains(QStringLiteral("capture: 1 in 4 frames as trash")));
        QVERIFY(rig.statusTexts.contains(QStringLiteral("capture off: %1 trash, %2 no-trash").arg(s.trash).arg(s.noTrash)));

        // On the robot's disk: every count is a row and a 300 x 300 JPEG in its label's folder.
        const auto rows = indexRows(dir);
        QCOMPARE(quint32(rows.value(QStringLiteral("trash")).size()), s.trash);
        QCOMPARE(quint32(rows.value(QStringLiteral("no-trash")).size()), s.noTrash);
        for (const QString& label : {QStringLiteral("trash"), QStringLiteral("no-trash")}) {
            QCOMPARE(quint32(QDir(dir + QLatin1Char('/') + label).entryList(QDir::Files).size()),
                     label == QLatin1String("trash") ? s.trash : s.noTrash);
            for (const QString& file : rows.value(label)) {
                QVERIFY2(file.startsWith(label + QStringLiteral("/cap-")), qPrintable(file));
                const QImage img(dir + QLatin1Char('/') + file);
                QCOMPARE(img.size(), QSize(300, 300));
            }
        }
    }

    // The panel showed 2 s (the usual default) for any robot, whatever the robot kept: one set to
    // 7 s by an earlier station read "1 frame in 2 s" on the next. A controller never told a
    // value asks the robot made active for its own, and the panel shows it without sending it.
    void regressionThePanelShowsTheRobotsOwnStandingStillInterval()
    {
        QTemporaryDir tmp;
        Rig rig({QStringLiteral("--capture-dir"), tmp.path() + QStringLiteral("/capture")});
        QTRY_VERIFY_WITH_TIMEOUT(rig.panel.stateText().startsWith(QStringLiteral("Ready")), 15000);
        rig.panel.stillBox()->setValue(7.0);
        QTRY_VERIFY_WITH_TIMEOUT(rig.panel.outcomeText().contains(QStringLiteral("capture standing still: 1 frame in 7 s")), 5000);

        CaptureController other; // another station's, on the same robot
        CapturePanel otherPanel;
        otherPanel.attach(&other);
        QCOMPARE(otherPanel.stillBox()->value(), 2.0);
        QSignalSpy read(&other, &CaptureController::stillIntervalRead);
        QSignalSpy sent(&other, &CaptureController::requestFinished);
        other.setVehicle(rig.station.connection().link(), rig.station.connection().activeVehicle());
        QTRY_COMPARE_WITH_TIMEOUT(read.count(), 1, 5000);
        QCOMPARE(read.first().at(0).toBool(), true);
        QCOMPARE(read.first().at(1).toDouble(), 7.0);
        QCOMPARE(otherPanel.stillBox()->value(), 7.0);
        QTest::qWait(300);
        QCOMPARE(sent.count(), 0); // shown, not sent back
        QVERIFY(otherPanel.outcomeText().isEmpty());
    }

    void aRobotWithoutACaptureFolderSaysWhy()
    {
        Rig rig({});
        QTRY_VERIFY_WITH_TIMEOUT(rig.panel.stateText().startsWith(QStringLiteral("Not enabled on this robot")), 15000);
        QVERIFY(rig.panel.countsText().contains(QStringLiteral("--capture-dir")));
        QVERIFY(!rig.panel.labelButton(QStringLiteral("trash"))->isEnabled());
        QSignalSpy finished(&rig.station.capture(), &CaptureController::requestFinished);
        rig.station.capture().setLabel(1); // as a script would, past the disabled button
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 5000);
        QCOMPARE(finished.first().at(0).toBool(), false);
        QVERIFY2(finished.first().at(1).toString().contains(QStringLiteral("not enabled on this robot")),
                 qPrintable(finished.first().at(1).toString()));
        QVERIFY(rig.panel.outcomeText().startsWith(QStringLiteral("Failed: capture is not enabled")));
        QTRY_VERIFY_WITH_TIMEOUT(rig.statusTexts.contains(QStringLiteral("capture not enabled here: no --capture-dir")), 3000);
        QVERIFY(rig.panel.labelButton(QStringLiteral("off"))->isChecked());
    }

    void aBrokenFolderStopsTheCaptureAndTheStationSaysSo()
    {
        QTemporaryDir tmp;
        const QString dir = tmp.path() + QStringLiteral("/capture");
        Rig rig({QStringLiteral("--capture-dir"), dir});
        QTRY_VERIFY_WITH_TIMEOUT(rig.panel.stateText().startsWith(QStringLiteral("Ready")), 15000);
        QTest::mouseClick(rig.panel.labelButton(QStringLiteral("no-trash")), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(rig.station.capture().status().noTrash >= 3, 10000);
        // The card's folder goes away under the robot: a file where the folder was.
        QVERIFY(QDir(dir + QStringLiteral("/no-trash")).removeRecursively());
        QFile blocker(dir + QStringLiteral("/no-trash"));
        QVERIFY(blocker.open(QIODevice::WriteOnly));
        blocker.close();
        QTRY_VERIFY_WITH_TIMEOUT(rig.panel.stateText().startsWith(QStringLiteral("STOPPED by an error")), 5000);
        QVERIFY(rig.panel.labelButton(QStringLiteral("off"))->isChecked());
        QTRY_VERIFY_WITH_TIMEOUT(!rig.statusTexts.filter(QStringLiteral("capture stopped: cannot write")).isEmpty(), 3000);
        // The panel says why in the robot's words.
        QTRY_VERIFY_WITH_TIMEOUT(rig.panel.outcomeText().startsWith(QStringLiteral("Robot: capture stopped: cannot write")), 3000);
        // Every frame counted before has its row; the rows say nothing of frames not written.
        QCOMPARE(quint32(indexRows(dir).value(QStringLiteral("no-trash")).size()), rig.station.capture().status().noTrash);
        // The operator fixes the folder and asks again: capture goes on.
        QVERIFY(QFile::remove(dir + QStringLiteral("/no-trash")));
        QVERIFY(QDir().mkpath(dir + QStringLiteral("/no-trash")));
        const quint32 before = rig.station.capture().status().noTrash;
        QTest::mouseClick(rig.panel.labelButton(QStringLiteral("no-trash")), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(rig.panel.stateText() == QStringLiteral("CAPTURING as NO TRASH"), 5000);
        QTRY_VERIFY_WITH_TIMEOUT(rig.station.capture().status().noTrash > before, 5000);
    }

    void theCommandLineCapturesToo()
    {
        QTemporaryDir tmp;
        const QString dir = tmp.path() + QStringLiteral("/capture");
        const quint16 port = comms::link::UdpTransport::freeLoopbackPort();
        OnboardSimOptions sim;
        sim.fieldPath = test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"));
        sim.exitWhenDone = false;
        sim.speedUp = 1;
        sim.executable = test::binary(QStringLiteral("parkbot-onboard"));
        sim.extraArguments = {QStringLiteral("--capture-dir"), dir};
        OnboardProcess robot(sim);
        robot.start(port);
        QProcess cli;
        cli.start(test::binary(QStringLiteral("parkbot")),
                  {QStringLiteral("dataset"), QStringLiteral("capture"), QStringLiteral("--link"), QStringLiteral("udp://:%1").arg(port),
                   QStringLiteral("--label"), QStringLiteral("trash"), QStringLiteral("--every"), QStringLiteral("2"),
                   QStringLiteral("--still"), QStringLiteral("0"), QStringLiteral("--seconds"), QStringLiteral("2"),
                   QStringLiteral("--json")});
        QVERIFY(cli.waitForFinished(30000));
        const QByteArray err = cli.readAllStandardError();
        QVERIFY2(cli.exitCode() == 0, err.constData());
        const QJsonObject o = QJsonDocument::fromJson(cli.readAllStandardOutput()).object();
        QCOMPARE(o.value(QStringLiteral("state")).toString(), QStringLiteral("ready")); // turned off at the end
        QCOMPARE(o.value(QStringLiteral("label")).toString(), QStringLiteral("off"));
        QCOMPARE(o.value(QStringLiteral("every")).toInt(), 2);
        const int trash = o.value(QStringLiteral("trash")).toInt();
        QCOMPARE(o.value(QStringLiteral("saved")).toInt(), trash);
        QVERIFY2(trash >= 15, err.constData()); // 2 s at 10 frames/s, and the second it takes to see the stop
        QCOMPARE(o.value(QStringLiteral("no_trash")).toInt(), 0);
        QCOMPARE(indexRows(dir).value(QStringLiteral("trash")).size(), trash);
        QVERIFY(err.contains("s: trash ")); // a progress line each second

        // Then no-trash, and the folder becomes a dataset that parkbot evaluate reads: capture,
        // split by time block, evaluate, as an operator checks a model on the park's own frames.
        cli.start(test::binary(QStringLiteral("parkbot")),
                  {QStringLiteral("dataset"), QStringLiteral("capture"), QStringLiteral("--link"), QStringLiteral("udp://:%1").arg(port),
                   QStringLiteral("--label"), QStringLiteral("no-trash"), QStringLiteral("--seconds"), QStringLiteral("2")});
        QVERIFY(cli.waitForFinished(30000));
        QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
        QVERIFY(cli.readAllStandardOutput().startsWith("capture ready (label off): trash "));
        const QString out = tmp.path() + QStringLiteral("/dataset");
        cli.start(test::binary(QStringLiteral("parkbot")), {QStringLiteral("dataset"), QStringLiteral("split"), dir, out,
                                                            QStringLiteral("--block-s"), QStringLiteral("0.4"),
                                                            QStringLiteral("--guard-s"), QStringLiteral("0.05"), QStringLiteral("--json")});
        QVERIFY(cli.waitForFinished(30000));
        QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
        const QJsonObject split = QJsonDocument::fromJson(cli.readAllStandardOutput()).object();
        const QJsonObject crops = split.value(QStringLiteral("crops")).toObject();
        const int testFrames = crops.value(QStringLiteral("test/trash")).toInt() + crops.value(QStringLiteral("test/no-trash")).toInt();
        QVERIFY2(crops.value(QStringLiteral("test/trash")).toInt() > 0 && crops.value(QStringLiteral("test/no-trash")).toInt() > 0,
                 QJsonDocument(split).toJson().constData());
        cli.start(test::binary(QStringLiteral("parkbot")),
                  {QStringLiteral("evaluate"), QStringLiteral("--model"), QStringLiteral("default"), out + QStringLiteral("/test"),
                   QStringLiteral("--json")});
        QVERIFY(cli.waitForFinished(60000));
        QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
        QCOMPARE(QJsonDocument::fromJson(cli.readAllStandardOutput()).object().value(QStringLiteral("n")).toInt(), testFrames);

        // A bad label is a usage error that says what is wrong.
        cli.start(test::binary(QStringLiteral("parkbot")),
                  {QStringLiteral("dataset"), QStringLiteral("capture"), QStringLiteral("--link"), QStringLiteral("udp://:%1").arg(port),
                   QStringLiteral("--label"), QStringLiteral("litter")});
        QVERIFY(cli.waitForFinished(10000));
        QCOMPARE(cli.exitCode(), 2);
        QVERIFY(cli.readAllStandardError().contains("--label 'litter': expected trash, no-trash or off"));
        cli.start(test::binary(QStringLiteral("parkbot")),
                  {QStringLiteral("dataset"), QStringLiteral("capture"), QStringLiteral("--link"), QStringLiteral("udp://:%1").arg(port),
                   QStringLiteral("--label"), QStringLiteral("trash"), QStringLiteral("--still"), QStringLiteral("-1")});
        QVERIFY(cli.waitForFinished(10000));
        QCOMPARE(cli.exitCode(), 2);
        QVERIFY(cli.readAllStandardError().contains("--still '-1': expected a number of seconds in 0..600"));
        robot.stop();
    }
};

QTEST_MAIN(TestCapture)
#include "test_capture.moc"
