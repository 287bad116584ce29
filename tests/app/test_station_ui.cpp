// The station's main window: menus and the About box, driven by key events.
#include "parkbot/ui/about_dialog.hpp"
#include "parkbot/ui/main_window.hpp"

#include <QApplication>
#include <QLabel>
#include <QMenuBar>
#include <QTest>
#include <QTimer>

class TestStationUi : public QObject {
    Q_OBJECT
private slots:
    void aboutBoxShowsVersions();
};

void TestStationUi::aboutBoxShowsVersions()
{
    parkbot::ui::MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QCOMPARE(window.windowTitle(), QStringLiteral("Parkbot Station"));

    QString aboutText;
    bool seen = false;
    // The About box is modal: inspect and close it from the event loop it runs.
    QTimer::singleShot(0, [&] {
        auto* dialog = qobject_cast<parkbot::ui::AboutDialog*>(QApplication::activeModalWidget());
        if (!dialog)
            return;
        seen = true;
        aboutText = dialog->findChild<QLabel*>(QStringLiteral("aboutText"))->text();
        QTest::keyClick(dialog, Qt::Key_Escape);
    });
    auto* about = window.findChild<QAction*>(QStringLiteral("actionAbout"));
    QVERIFY(about);
    about->trigger();
    QVERIFY(seen);
    QVERIFY(aboutText.contains(QStringLiteral(PARKBOT_VERSION_STRING)));
    QVERIFY(aboutText.contains(QString::fromLatin1(qVersion())));
    QVERIFY(!QApplication::activeModalWidget());
}

QTEST_MAIN(TestStationUi)
#include "test_station_ui.moc"
