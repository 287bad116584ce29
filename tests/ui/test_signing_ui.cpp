// The signing dialog and the link-security indicator, driven with clicks and keys: a passphrase
// gives the SHA-256 key (MAVProxy's derivation), a generated one differs each time, the key file
// is written 0600 and loads back, bad input is said in the dialog, "Attach" hands over the
// setting value the connection stores; the indicator shows signed / not signed in words and a
// padlock, and the rejected count of a real signed link pair that receives a forged frame.
#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/link/signing_keys.hpp"
#include "parkbot/comms/link/udp_transport.hpp"
#include "parkbot/comms/mavlink/messages_common.hpp"
#include "parkbot/comms/vehicle/mav_enums.hpp"
#include "parkbot/ui/security/signing_dialog.hpp"
#include "parkbot/ui/security/signing_status_indicator.hpp"

#include <QApplication>
#include <QCheckBox>
#include <QKeyEvent>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <sys/stat.h>

using namespace parkbot;
using namespace parkbot::comms;

class TestSigningUi : public QObject {
    Q_OBJECT
private slots:
    void passphraseGivesTheSha256Key();
    void generateSaveLoadAttach();
    void badInputIsSaid();
    void indicatorShowsSignedAndRejected();
};

void TestSigningUi::passphraseGivesTheSha256Key()
{
    ui::security::SigningDialog d;
    d.show();
    auto* phrase = d.findChild<QLineEdit*>(QStringLiteral("passphrase"));
    auto* hex = d.findChild<QLineEdit*>(QStringLiteral("keyHex"));
    QVERIFY(phrase && hex);
    QVERIFY(!d.key());
    QTest::keyClicks(phrase, QStringLiteral("abc"));
    QCOMPARE(hex->text(), QStringLiteral("ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"));
    QCOMPARE(d.findChild<QLabel*>(QStringLiteral("fingerprint"))->text(), link::keyFingerprint(*d.key()));
    QVERIFY(d.findChild<QPushButton*>(QStringLiteral("saveKey"))->isEnabled());
}

void TestSigningUi::generateSaveLoadAttach()
{
    QTemporaryDir dir;
    ui::security::SigningDialog d;
    d.show();
    auto* phrase = d.findChild<QLineEdit*>(QStringLiteral("passphrase"));
    QTest::mouseClick(d.findChild<QPushButton*>(QStringLiteral("generatePassphrase")), Qt::LeftButton);
    const QString first = phrase->text();
    QCOMPARE(first.size(), 35);
    QCOMPARE(*d.key(), link::keyFromPassphrase(first));
    const QString snapshots = qEnvironmentVariable("PARKBOT_UI_SNAPSHOT_DIR"); // for looking at it by eye
    if (!snapshots.isEmpty())
        d.grab().save(snapshots + QStringLiteral("/signing-dialog.png"));
    QTest::mouseClick(d.findChild<QPushButton*>(QStringLiteral("generatePassphrase")), Qt::LeftButton);
    QVERIFY(phrase->text() != first);
    QTest::mouseClick(d.findChild<QPushButton*>(QStringLiteral("randomKey")), Qt::LeftButton);
    QVERIFY(phrase->text().isEmpty());
    const auto key = *d.key();
    const QString path = dir.filePath(QStringLiteral("robot.key"));
    QVERIFY(d.saveKeyFile(path));
    struct stat st {};
    QCOMPARE(::stat(path.toLocal8Bit().constData(), &st), 0);
    QCOMPARE(st.st_mode & 0777, 0600u);
    QCOMPARE(link::loadSigningKeyFile(path), key);
    QVERIFY(d.findChild<QLabel*>(QStringLiteral("message"))->text().contains(QStringLiteral("--signing-key")));

    // A second dialog loads the file: the same key.
    ui::security::SigningDialog e;
    QVERIFY(e.loadKeyFile(path));
    QCOMPARE(*e.key(), key);

    // Attach: the setting value carries the key and the strictness; the dialog opens from it again.
    QSignalSpy chosen(&d, &ui::security::SigningDialog::signingChosen);
    d.findChild<QCheckBox*>(QStringLiteral("requireSigned"))->setChecked(false);
    QTest::mouseClick(d.findChild<QPushButton*>(QStringLiteral("attach")), Qt::LeftButton);
    QCOMPARE(chosen.size(), 1);
    const QString value = chosen.at(0).at(0).toString();
    QCOMPARE(value, QStringLiteral("v1:%1:allow-unsigned").arg(link::keyToHex(key)));
    QCOMPARE(d.result(), int(QDialog::Accepted));
    ui::security::SigningDialog again(value);
    QCOMPARE(*again.key(), key);
    QVERIFY(!again.options().requireSigned);
    // "No signing" attaches an empty value.
    QTest::mouseClick(again.findChild<QPushButton*>(QStringLiteral("noSigning")), Qt::LeftButton);
    QVERIFY(again.settingValue().isEmpty());
}

void TestSigningUi::badInputIsSaid()
{
    QTemporaryDir dir;
    ui::security::SigningDialog d(QStringLiteral("v1:1234:require"));
    auto* message = d.findChild<QLabel*>(QStringLiteral("message"));
    QVERIFY2(message->text().contains(QStringLiteral("64 hex digits")), qPrintable(message->text()));
    QVERIFY(!d.key());
    auto* hex = d.findChild<QLineEdit*>(QStringLiteral("keyHex"));
    QTest::keyClicks(hex, QString(62, QLatin1Char('a')) + QStringLiteral("zz"));
    QVERIFY(!d.key());
    QVERIFY2(message->text().contains(QStringLiteral("not hex")), qPrintable(message->text()));
    QVERIFY(!d.saveKeyFile(dir.filePath(QStringLiteral("none.key"))));
    QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("none.key"))));
    const QString shortFile = dir.filePath(QStringLiteral("short.key"));
    {
        QFile f(shortFile);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("abcd\n");
    }
    QFile::setPermissions(shortFile, QFile::ReadOwner | QFile::WriteOwner);
    QVERIFY(!d.loadKeyFile(shortFile));
    QVERIFY2(message->text().contains(shortFile), qPrintable(message->text()));
    auto* phrase = d.findChild<QLineEdit*>(QStringLiteral("passphrase"));
    QTest::keyClicks(phrase, QStringLiteral("gr"));
    QKeyEvent umlaut(QEvent::KeyPress, Qt::Key_unknown, Qt::NoModifier, QStringLiteral("\u00fc")); // typed on a German keyboard
    QApplication::sendEvent(phrase, &umlaut);
    QCOMPARE(phrase->text(), QStringLiteral("gr\u00fc"));
    QVERIFY(!d.key());
    QVERIFY2(message->text().contains(QStringLiteral("ASCII")), qPrintable(message->text()));
}

void TestSigningUi::indicatorShowsSignedAndRejected()
{
    const quint16 port = link::UdpTransport::freeLoopbackPort();
    link::MavlinkLink station(std::make_unique<link::UdpTransport>(QString(), port), vehicle::kStationSysid, vehicle::kStationCompid);
    link::MavlinkLink intruder(std::make_unique<link::UdpTransport>(QStringLiteral("127.0.0.1"), port), 7, 1);
    station.start();
    intruder.start();
    ui::security::SigningStatusIndicator indicator;
    indicator.show();
    indicator.watch(&station);
    QVERIFY2(indicator.text().startsWith(QStringLiteral("Link NOT signed")), qPrintable(indicator.text()));
    // The station binds on its own thread; on a loaded machine that can come after the first
    // datagrams, which the kernel then drops. One plain frame received proves it listens.
    mavlink::msg::Heartbeat hb;
    // (Regression: the CI run of stop 15 counted fewer than 5 rejections: forged frames sent before the bind.)
    for (int tries = 0; tries < 50 && station.statistics().framesIn == 0; ++tries) {
        intruder.send(hb);
        QTest::qWait(200);
    }
    QVERIFY(station.statistics().framesIn > 0);
    std::uint64_t plainFramesIn = 0;
    do { // until no plain frame is still on its way
        plainFramesIn = station.statistics().framesIn;
        QTest::qWait(300);
    } while (station.statistics().framesIn != plainFramesIn);
    station.setSigning(link::generateSigningKey(), link::kStationSigningLinkId, true);
    intruder.setSigning(link::generateSigningKey(), 3, false); // another key
    for (int i = 0; i < 5; ++i) {
        intruder.send(hb);
        QTest::qWait(30);
    }
    QTRY_VERIFY_WITH_TIMEOUT(indicator.text().contains(QStringLiteral("rejected: 5")), 4000);
    QVERIFY2(indicator.text().startsWith(QStringLiteral("Link signed ")), qPrintable(indicator.text()));
    QVERIFY(indicator.toolTip().contains(QStringLiteral("5 bad signature")));
    if (const QString dir = qEnvironmentVariable("PARKBOT_UI_SNAPSHOT_DIR"); !dir.isEmpty())
        indicator.grab().save(dir + QStringLiteral("/signing-indicator.png"));
    const auto s = station.statistics();
    QCOMPARE(s.rejectedBadSignature, std::uint64_t(5));
    QCOMPARE(s.framesIn, plainFramesIn); // none of the forged ones got through
    station.clearSigning();
    QTRY_VERIFY_WITH_TIMEOUT(indicator.text().startsWith(QStringLiteral("Link NOT signed")), 3000);
}

QTEST_MAIN(TestSigningUi)
#include "test_signing_ui.moc"
