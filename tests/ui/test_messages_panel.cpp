// The live messages panel (ui/livemap MessagesPanel) and its model: bounded and model-tested,
// filtered by severity and text, following the newest row unless the operator reads back, and
// counting important messages until they have been on screen.
#include "parkbot/ui/livemap/messages_panel.hpp"

#include <QAbstractItemModelTester>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTest>
#include <QTreeView>

using namespace parkbot;
using namespace parkbot::ui;
using namespace parkbot::ui::livemap;

class TestMessagesPanel : public QObject {
    Q_OBJECT
private slots:
    void messagesModelPassesTheTesterAndIsBounded();
    void messagesFilterBySeverityAndText();
    void messagesBadgeStaysUntilSeen();
    void regressionReadingBackSaysNewMessagesCame();
    void regressionABurstOfMessagesIsFollowed();
};

void TestMessagesPanel::messagesModelPassesTheTesterAndIsBounded()
{
    MessageLogModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    MessageFilterProxy proxy;
    proxy.setSourceModel(&model);
    QAbstractItemModelTester proxyTester(&proxy, QAbstractItemModelTester::FailureReportingMode::QtTest);
    model.setCapacity(50);
    for (int k = 0; k < 120; ++k)
        model.append(k % 8, QStringLiteral("message %1").arg(k), k % 2 == 0);
    QCOMPARE(model.rowCount(), 50);
    QCOMPARE(model.droppedCount(), quint64(70));
    QCOMPARE(model.message(0).text, QStringLiteral("message 70"));
    QCOMPARE(model.rowOfSerial(71), 0);
    QCOMPARE(model.rowOfSerial(3), -1);
    proxy.setMaxSeverity(3);
    proxy.setText(QStringLiteral("message 11"));
    model.setCapacity(10);
    QCOMPARE(model.rowCount(), 10);

    // A severity that is not MAVLink's is kept, as a warning that says so.
    model.append(12, QStringLiteral("odd"), true);
    const LogMessage& odd = model.message(model.rowCount() - 1);
    QCOMPARE(odd.severity, 4);
    QVERIFY(odd.text.contains(QStringLiteral("12")) && odd.text.contains(QStringLiteral("odd")));
    QCOMPARE(model.data(model.index(model.rowCount() - 1, MessageLogModel::ColSeverity)).toString(), severityName(4));
    model.clear();
    QCOMPARE(model.rowCount(), 0);
}

void TestMessagesPanel::messagesFilterBySeverityAndText()
{
    MessagesPanel panel;
    QAbstractItemModelTester tester(panel.proxy(), QAbstractItemModelTester::FailureReportingMode::QtTest);
    for (int s = 0; s <= 7; ++s)
        panel.addRobotStatusText(s, QStringLiteral("robot says %1").arg(severityName(s)));
    panel.addStationEvent(4, QStringLiteral("Battery low: 21 %"));
    panel.addStationEvent(6, QStringLiteral("Plan uploaded"));
    QCOMPARE(panel.proxy()->rowCount(), 10);
    // "WARNING and worse": severities 0..4.
    const int idx = panel.severityFilter()->findData(4);
    QVERIFY(idx >= 0);
    panel.severityFilter()->setCurrentIndex(idx);
    QCOMPARE(panel.proxy()->rowCount(), 6);
    for (int r = 0; r < panel.proxy()->rowCount(); ++r)
        QVERIFY(panel.proxy()->index(r, 0).data(MessageLogModel::SeverityRole).toInt() <= 4);
    QTest::keyClicks(panel.textFilter(), QStringLiteral("battery"));
    QCOMPARE(panel.proxy()->rowCount(), 1);
    QCOMPARE(panel.proxy()->index(0, MessageLogModel::ColSource).data().toString(), QStringLiteral("station"));
    // Icon AND text in the severity column; important rows bold.
    const QModelIndex sev = panel.proxy()->index(0, MessageLogModel::ColSeverity);
    QCOMPARE(sev.data().toString(), severityName(4));
    QVERIFY(!sev.data(Qt::DecorationRole).value<QIcon>().isNull());
    QVERIFY(sev.data(Qt::FontRole).value<QFont>().bold());
    panel.textFilter()->clear();
    panel.severityFilter()->setCurrentIndex(panel.severityFilter()->findData(7));
    QCOMPARE(panel.proxy()->rowCount(), 10);
}

// Found in an audit: scrolled up to read back, the list stopped following and sat two minutes
// behind the newest message, with nothing saying that more had come.
void TestMessagesPanel::regressionReadingBackSaysNewMessagesCame()
{
    MessagesPanel panel;
    panel.resize(420, 300);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    for (int i = 0; i < 80; ++i)
        panel.addStationEvent(6, QStringLiteral("line %1").arg(i));
    QTRY_VERIFY(panel.view()->verticalScrollBar()->maximum() > 0);
    QTRY_COMPARE(panel.view()->verticalScrollBar()->value(), panel.view()->verticalScrollBar()->maximum()); // following
    QVERIFY(!panel.showNewestButton()->isVisible());
    panel.view()->verticalScrollBar()->setValue(0); // reading back
    panel.addStationEvent(6, QStringLiteral("new one"));
    panel.addStationEvent(6, QStringLiteral("new two"));
    QVERIFY(panel.showNewestButton()->isVisible());
    QVERIFY2(panel.showNewestButton()->text().startsWith(QStringLiteral("2 new below")), qPrintable(panel.showNewestButton()->text()));
    QCOMPARE(panel.view()->verticalScrollBar()->value(), 0); // not yanked away from what is read
    QTest::mouseClick(panel.showNewestButton(), Qt::LeftButton);
    QCOMPARE(panel.view()->verticalScrollBar()->value(), panel.view()->verticalScrollBar()->maximum());
    QVERIFY(!panel.showNewestButton()->isVisible());

    // Reading back through a filter: a message it hides is not "new below"; a new filter
    // follows the newest again.
    auto* text = panel.findChild<QLineEdit*>(QStringLiteral("textFilter"));
    QVERIFY(text);
    text->setText(QStringLiteral("line"));
    QTRY_VERIFY(panel.view()->verticalScrollBar()->maximum() > 0);
    panel.view()->verticalScrollBar()->setValue(0);
    panel.addStationEvent(6, QStringLiteral("hidden by the filter"));
    QVERIFY(!panel.showNewestButton()->isVisible());
    panel.addStationEvent(6, QStringLiteral("line 80"));
    QVERIFY(panel.showNewestButton()->text().startsWith(QStringLiteral("1 new below")));
    text->setText(QStringLiteral("line 8"));
    QVERIFY(!panel.showNewestButton()->isVisible());
    QTRY_COMPARE(panel.view()->verticalScrollBar()->value(), panel.view()->verticalScrollBar()->maximum());
}

// Seen on the demo after a 10 s outage: "17 new below", the list no longer following the newest
// though nobody had scrolled. The unseen badge had appeared and shrunk the list: fewer rows shown
// moved the bottom away from where the list stood. Following stays the operator's choice, made by
// scrolling; the list's own size and bursts of rows do not change it.
void TestMessagesPanel::regressionABurstOfMessagesIsFollowed()
{
    MessagesPanel panel;
    panel.resize(700, 400);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    for (int i = 0; i < 40; ++i)
        panel.addStationEvent(6, QStringLiteral("line %1").arg(i));
    QTRY_VERIFY(panel.view()->verticalScrollBar()->maximum() > 5);
    QTRY_COMPARE(panel.view()->verticalScrollBar()->value(), panel.view()->verticalScrollBar()->maximum());
    QTest::qWait(100);
    panel.resize(700, 200); // some five rows fewer
    QTest::qWait(100);
    for (int i = 0; i < 17; ++i) // no event processed in between
        panel.addRobotStatusText(6, QStringLiteral("buffered %1").arg(i));
    QVERIFY(!panel.showNewestButton()->isVisible());
    QTest::qWait(100); // the list lays the rows out
    QTRY_COMPARE(panel.view()->verticalScrollBar()->value(), panel.view()->verticalScrollBar()->maximum());
    QVERIFY(!panel.showNewestButton()->isVisible());
    const QModelIndex newest = panel.view()->model()->index(panel.view()->model()->rowCount() - 1, 0);
    QVERIFY(panel.view()->viewport()->rect().intersects(panel.view()->visualRect(newest)));
}

void TestMessagesPanel::messagesBadgeStaysUntilSeen()
{
    MessagesPanel panel;
    panel.resize(360, 400);
    QSignalSpy badge(&panel, &MessagesPanel::unseenImportantChanged);
    // Hidden panel: important ones count, others do not, and they stay.
    panel.addRobotStatusText(2, QStringLiteral("Geofence breach"));
    panel.addRobotStatusText(6, QStringLiteral("Lane 4 done"));
    panel.addStationEvent(4, QStringLiteral("RTK corrections stale"));
    panel.addRobotStatusText(3, QStringLiteral("Rake jammed"));
    panel.addRobotStatusText(7, QStringLiteral("debug"));
    QCOMPARE(panel.unseenImportant(), 3);
    QCOMPARE(badge.last().at(0).toInt(), 3);
    QTest::qWait(1500);
    QCOMPARE(panel.unseenImportant(), 3);
    // The acknowledge button clears them.
    QVERIFY(panel.acknowledgeButton()->isEnabled());
    QTest::mouseClick(panel.acknowledgeButton(), Qt::LeftButton);
    QCOMPARE(panel.unseenImportant(), 0);
    QCOMPARE(badge.last().at(0).toInt(), 0);

    // Shown: a new warning on screen is seen after about a second.
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    panel.addRobotStatusText(4, QStringLiteral("Cross-track error 0.4 m"));
    QCOMPARE(panel.unseenImportant(), 1);
    QTRY_COMPARE_WITH_TIMEOUT(panel.unseenImportant(), 0, 4000);

    // Filtered out of the view it is not seen, until the filter shows it.
    panel.severityFilter()->setCurrentIndex(panel.severityFilter()->findData(2));
    panel.addRobotStatusText(4, QStringLiteral("Battery 20 %"));
    QTest::qWait(1800);
    QCOMPARE(panel.unseenImportant(), 1);
    panel.severityFilter()->setCurrentIndex(panel.severityFilter()->findData(7));
    QTRY_COMPARE_WITH_TIMEOUT(panel.unseenImportant(), 0, 4000);

    // Scrolled away (operator reading back): a new one is not on screen, so it stays.
    for (int k = 0; k < 200; ++k)
        panel.addRobotStatusText(6, QStringLiteral("info %1").arg(k));
    QTest::qWait(50);
    panel.view()->scrollToTop();
    panel.addRobotStatusText(3, QStringLiteral("Wheel motor fault"));
    QTest::qWait(1800);
    QCOMPARE(panel.unseenImportant(), 1);
    panel.view()->scrollToBottom();
    QTRY_COMPARE_WITH_TIMEOUT(panel.unseenImportant(), 0, 4000);
}

QTEST_MAIN(TestMessagesPanel)
#include "test_messages_panel.moc"
