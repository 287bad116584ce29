// The station window on an operator's screen, as drawn: the readiness bar in its state's colour,
// the newest messages and every command on a 1366 x 768 laptop, the status bar's message fitted
// to its room, and the command line answered where there is no display at all.
#include "station.hpp"
#include "station_test_setup.hpp"

#include "parkbot/comms/link/udp_transport.hpp"
#include "parkbot/ui/live/readiness_bar.hpp"
#include "parkbot/ui/livemap/messages_panel.hpp"
#include "parkbot/ui/main_window.hpp"
#include "parkbot/ui/map/map_view.hpp"
#include "test_data.hpp"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QLabel>
#include <QLayout>
#include <QProcess>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeView>

#include <algorithm>
#include <tuple>

using namespace parkbot;

class TestStationScreen : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void regressionTheReadinessBarIsPaintedInItsStatesColour();
    void regressionTheCommandLineIsAnsweredWithoutADisplay();
    void regressionTheNewestMessagesAreOnScreenAtALaptopSize();

private:
    QTemporaryDir dir_;
    station::StationOptions options() const { return test::stationOptions(dir_); }
};

void TestStationScreen::initTestCase()
{
    test::prepareStationTest(QStringLiteral("test_station_screen"));
    QVERIFY(dir_.isValid());
}

void TestStationScreen::init()
{
    QSettings().clear();
}

// Seen on the screenshots: the readiness bar in the window's toolbar was painted white with black
// text in every state (RUNNING, NOT CONNECTED...), the colour its state names never shown.
void TestStationScreen::regressionTheReadinessBarIsPaintedInItsStatesColour()
{
    station::Station s(options());
    QVERIFY(s.start());
    QVERIFY(QTest::qWaitForWindowExposed(s.window()));
    auto* bar = s.window()->findChild<ui::live::ReadinessBar*>(QStringLiteral("readinessBar"));
    QVERIFY(bar);
    QVERIFY(bar->stateText().contains(QStringLiteral("NOT CONNECTED")));
    // The window as drawn, not the bar's own palette: a point inside the frame, past the text.
    const QImage shot = s.window()->grab().toImage();
    const QPoint inside = bar->mapTo(s.window(), QPoint(bar->width() - 8, bar->height() / 2));
    const QColor seen = shot.pixelColor(s.window()->devicePixelRatio() * inside);
    QVERIFY2(seen.lightness() < 100, qPrintable(QStringLiteral("the bar is drawn %1 at (%2, %3), not dark grey")
                                                    .arg(seen.name()).arg(inside.x()).arg(inside.y())));
    // And its words in white on it (they were black, the toolbar's button text).
    auto* state = bar->findChildren<QLabel*>().value(0);
    QVERIFY(state && state->text() == bar->stateText());
    const QRect words(state->mapTo(s.window(), QPoint(0, 0)), state->size());
    int light = 0;
    for (int y = words.top(); y <= words.bottom(); ++y)
        for (int x = words.left(); x <= words.right(); ++x)
            light += shot.pixelColor(s.window()->devicePixelRatio() * QPoint(x, y)).lightness() > 200;
    QVERIFY2(light > 50, qPrintable(QStringLiteral("%1 light pixels in the state's words").arg(light)));
}

// Seen over SSH: `parkbot-station --help` with no display aborted ("could not connect to display",
// "no Qt platform plugin could be initialized"), and so did a usage mistake, before a word of
// help or of the mistake. The command line is answered before the window system is needed.
void TestStationScreen::regressionTheCommandLineIsAnsweredWithoutADisplay()
{
    const auto run = [](const QStringList& args) {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove(QStringLiteral("DISPLAY"));
        env.remove(QStringLiteral("WAYLAND_DISPLAY"));
        env.remove(QStringLiteral("QT_QPA_PLATFORM"));
        p.setProcessEnvironment(env);
        p.start(test::binary(QStringLiteral("parkbot-station")), args);
        const bool finished = p.waitForFinished(20000);
        if (!finished || p.exitStatus() != QProcess::NormalExit)
            qWarning() << "parkbot-station" << args << (finished ? "crashed" : "did not finish");
        return std::make_tuple(finished && p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError()));
    };
    const auto [helpCode, helpOut, helpErr] = run({QStringLiteral("--help")});
    QCOMPARE(helpCode, 0);
    QVERIFY2(helpOut.contains(QStringLiteral("--demo")) && helpOut.contains(QStringLiteral("parkbot-station")), qPrintable(helpOut + helpErr));
    const auto [versionCode, versionOut, versionErr] = run({QStringLiteral("--version")});
    QCOMPARE(versionCode, 0);
    QVERIFY2(versionOut.contains(QStringLiteral("parkbot-station")), qPrintable(versionOut + versionErr));
    const auto [badCode, badOut, badErr] = run({QStringLiteral("--speed-up"), QStringLiteral("5")});
    QCOMPARE(badCode, 2);
    QVERIFY2(badErr.contains(QStringLiteral("--field and --speed-up belong to --demo")), qPrintable(badErr));
    const auto [unknownCode, unknownOut, unknownErr] = run({QStringLiteral("--no-such-option")});
    QCOMPARE(unknownCode, 1);
    QVERIFY2(unknownErr.contains(QStringLiteral("no-such-option")), qPrintable(unknownErr));
    // And the window itself, with no display, says so in one line rather than Qt's abort.
    const auto [guiCode, guiOut, guiErr] = run({});
    QCOMPARE(guiCode, 1);
    QVERIFY2(guiErr.contains(QStringLiteral("parkbot-station: no display")), qPrintable(guiErr));
}

// Seen on the demo at 1366 x 768: the Messages dock showed three rows ending a minute back, its
// newest rows and the message detail scrolled out of the dock. At 1366 x 768 neither Messages
// nor Commands needs scrolling. (At 1366 x 740, a laptop's screen under a desktop panel, the
// Commands dock is 7 px short: the second answer line is cut.)
void TestStationScreen::regressionTheNewestMessagesAreOnScreenAtALaptopSize()
{
    {
        // A message given before the window is laid out is shown, not dropped for want of room.
        ui::MainWindow early;
        QCOMPARE(early.statusBar()->currentMessage(), QStringLiteral("No robot connected"));
    }
    station::StationOptions o = options();
    o.linkUrl = QStringLiteral("udp://:%1").arg(comms::link::UdpTransport::freeLoopbackPort());
    station::Station s(o);
    QVERIFY(s.start());
    s.window()->showNormal();
    s.window()->resize(1366, 768);
    QVERIFY(QTest::qWaitForWindowExposed(s.window()));
    QTRY_COMPARE(s.window()->size(), QSize(1366, 768));
    // The default layout as a first start at this size makes it (the test screen is smaller).
    auto* reset = s.window()->findChild<QAction*>(QStringLiteral("actionResetPanelLayout"));
    QVERIFY(reset);
    reset->trigger();
    QTest::qWait(50);
    // The Messages dock needs no scrolling: the list scrolls within itself to its newest row.
    auto* scroll = s.window()->findChild<QScrollArea*>(QStringLiteral("dockMessagesScroll"));
    QVERIFY(scroll && scroll->widget());
    QTRY_COMPARE(scroll->verticalScrollBar()->maximum(), 0);
    // Nor does Commands: all nine buttons stand in it (a layout that gave the status panel more
    // height left two rows of buttons, the e-stop clearing among them, under its edge).
    auto* commandsScroll = s.window()->findChild<QScrollArea*>(QStringLiteral("dockCommandsScroll"));
    QVERIFY(commandsScroll);
    QCOMPARE(commandsScroll->verticalScrollBar()->maximum(), 0);
    auto* detail = s.window()->findChild<QLabel*>(QStringLiteral("messageDetail"));
    QVERIFY(detail);
    QVERIFY2(!detail->visibleRegion().isEmpty(), "the message detail is off the window");
    // The newest of many messages is on screen, in the list and in full beside it.
    auto* panel = s.window()->findChild<ui::livemap::MessagesPanel*>();
    QVERIFY(panel);
    QVERIFY(panel->detailBesideList());
    for (int i = 0; i < 12; ++i)
        panel->addStationEvent(6, QStringLiteral("event %1").arg(i));
    auto* view = panel->findChild<QTreeView*>(QStringLiteral("messagesView"));
    QVERIFY(view);
    const QModelIndex newest = view->model()->index(view->model()->rowCount() - 1, 0);
    QTRY_VERIFY(view->viewport()->rect().contains(view->visualRect(newest)));
    QVERIFY(!view->visibleRegion().isEmpty());
    QTRY_VERIFY2(detail->text().contains(QStringLiteral("event 11")), qPrintable(detail->text()));

    // And a station message in the status bar ends in an ellipsis before the permanent figures
    // instead of being cut mid-word under them.
    // The cursor's coordinates stand there only while the cursor is over the map.
    QStatusBar* bar = s.window()->statusBar();
    auto* cursor = bar->findChild<QLabel*>(QStringLiteral("cursorLabel"));
    QVERIFY(cursor && !cursor->isVisible());
    const auto textEnd = [bar] { return bar->fontMetrics().horizontalAdvance(bar->currentMessage()); };
    const auto firstFigure = [bar] {
        int x = bar->width();
        for (const QWidget* w : bar->findChildren<QWidget*>(Qt::FindDirectChildrenOnly))
            if (w->isVisible() && w->x() > 0)
                x = std::min(x, w->x());
        return x;
    };
    const QString shortText = QStringLiteral("Link lost: no frame from the robot for 3 s");
    s.window()->showStatus(shortText);
    QCOMPARE(bar->currentMessage(), shortText); // whole: it had 190 px at 1366 and was cut
    const QString longText = shortText + QStringLiteral(", and then").repeated(40);
    s.window()->showStatus(longText);
    QVERIFY2(bar->currentMessage().endsWith(QChar(0x2026)), qPrintable(bar->currentMessage()));
    QVERIFY2(textEnd() < firstFigure(), qPrintable(QStringLiteral("%1 px of text, the figures start at %2").arg(textEnd()).arg(firstFigure())));
    // The cursor comes onto the map: its coordinates take room, and the message fits again (it was
    // elided once, and the coordinates then cut it mid-word).
    const int before = textEnd();
    QWidget* mapViewport = s.window()->mapView()->viewport();
    QTest::mouseMove(mapViewport, mapViewport->rect().center());
    QTRY_VERIFY(cursor->isVisible() && cursor->text().contains(QStringLiteral("\u00B0")));
    QTRY_VERIFY2(textEnd() < cursor->x(), qPrintable(QStringLiteral("%1 px of text, the cursor's figures at %2").arg(textEnd()).arg(cursor->x())));
    QVERIFY(textEnd() < before);
    QCOMPARE(s.window()->statusText(), longText); // kept whole, to show again when there is room
}

QTEST_MAIN(TestStationScreen)
#include "test_station_screen.moc"
