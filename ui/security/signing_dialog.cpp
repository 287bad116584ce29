#include "parkbot/ui/security/signing_dialog.hpp"

#include "parkbot/core/error.hpp"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFontDatabase>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace parkbot::ui::security {

namespace link = comms::link;

SigningDialog::SigningDialog(const QString& current, QWidget* parent) : QDialog(parent)
{
    setWindowTitle(tr("Link security: MAVLink signing"));
    auto* intro = new QLabel(tr("With a signing key every frame on the link is signed, and the robot refuses commands "
                                "that are not signed with the same key. Put the key on the robot as a key file, or type "
                                "the passphrase into the other tool. On the robot:\n    parkbot-onboard --signing-key FILE"),
                             this);
    intro->setWordWrap(true);

    passphrase_ = new QLineEdit(this);
    passphrase_->setObjectName(QStringLiteral("passphrase"));
    passphrase_->setPlaceholderText(tr("type a passphrase, or press Generate"));
    passphrase_->setToolTip(tr("The key is the SHA-256 of this ASCII passphrase, as MAVProxy and Mission Planner derive it"));
    auto* generate = new QPushButton(tr("&Generate passphrase"), this);
    generate->setObjectName(QStringLiteral("generatePassphrase"));
    generate->setToolTip(tr("A random passphrase of 30 letters and digits (about 149 bits)"));
    auto* random = new QPushButton(tr("New &random key"), this);
    random->setObjectName(QStringLiteral("randomKey"));
    random->setToolTip(tr("32 random bytes from the operating system (no passphrase form)"));

    const QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    hex_ = new QLineEdit(this);
    hex_->setObjectName(QStringLiteral("keyHex"));
    hex_->setFont(mono);
    hex_->setPlaceholderText(tr("64 hex digits"));
    hex_->setToolTip(tr("The 32-byte key in hex, as the key file holds it; paste a key here to use it"));
    hex_->setMinimumWidth(QFontMetrics(mono).horizontalAdvance(QString(66, QLatin1Char('0'))));
    fingerprint_ = new QLabel(tr("none"), this);
    fingerprint_->setObjectName(QStringLiteral("fingerprint"));
    fingerprint_->setFont(mono);
    fingerprint_->setToolTip(tr("Compare with the fingerprint the robot's key gives: the same key gives the same one"));
    requireSigned_ = new QCheckBox(tr("Refuse &unsigned frames (recommended)"), this);
    requireSigned_->setObjectName(QStringLiteral("requireSigned"));
    requireSigned_->setChecked(true);
    requireSigned_->setToolTip(tr("Off: frames without a signature are still accepted (like --signing-allow-unsigned)"));

    message_ = new QLabel(this);
    message_->setObjectName(QStringLiteral("message"));
    message_->setWordWrap(true);

    save_ = new QPushButton(tr("&Save key file..."), this);
    save_->setObjectName(QStringLiteral("saveKey"));
    save_->setToolTip(tr("Writes the key file (64 hex digits, readable only by you) to copy onto the robot"));
    auto* load = new QPushButton(tr("&Load key file..."), this);
    load->setObjectName(QStringLiteral("loadKey"));
    load->setToolTip(tr("Reads a key file made here or by parkbot"));
    auto* none = new QPushButton(tr("&No signing"), this);
    none->setObjectName(QStringLiteral("noSigning"));
    none->setToolTip(tr("Remove the key from this connection (anyone on the link may command the robot)"));

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
    attach_ = buttons->addButton(tr("&Attach to connection"), QDialogButtonBox::AcceptRole);
    attach_->setObjectName(QStringLiteral("attach"));
    attach_->setToolTip(tr("Use this key on the connection and remember it with the connection"));

    auto* phraseRow = new QHBoxLayout;
    phraseRow->addWidget(passphrase_, 1);
    phraseRow->addWidget(generate);
    auto* form = new QFormLayout;
    form->addRow(tr("Passphrase:"), phraseRow);
    form->addRow(QString(), random);
    form->addRow(tr("Key (hex):"), hex_);
    form->addRow(tr("Fingerprint:"), fingerprint_);
    form->addRow(QString(), requireSigned_);
    auto* fileRow = new QHBoxLayout;
    fileRow->addWidget(save_);
    fileRow->addWidget(load);
    fileRow->addStretch(1);
    fileRow->addWidget(none);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(intro);
    layout->addLayout(form);
    layout->addLayout(fileRow);
    layout->addWidget(message_);
    layout->addWidget(buttons);

    connect(generate, &QPushButton::clicked, this, &SigningDialog::newPassphrase);
    connect(random, &QPushButton::clicked, this, &SigningDialog::newRandomKey);
    connect(none, &QPushButton::clicked, this, &SigningDialog::clearKey);
    connect(passphrase_, &QLineEdit::textEdited, this, &SigningDialog::onPassphraseEdited);
    connect(hex_, &QLineEdit::textEdited, this, &SigningDialog::onHexEdited);
    connect(save_, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save signing key file"), QStringLiteral("parkbot.key"),
                                                          tr("Key files (*.key);;All files (*)"));
        if (!path.isEmpty())
            saveKeyFile(path);
    });
    connect(load, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Load signing key file"), QString(),
                                                          tr("Key files (*.key);;All files (*)"));
        if (!path.isEmpty())
            loadKeyFile(path);
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(buttons, &QDialogButtonBox::accepted, this, [this] {
        emit signingChosen(settingValue());
        accept();
    });

    try {
        const link::SigningOptions o = link::signingOptionsFromSetting(current, tr("the connection's signing setting"));
        key_ = o.key;
        requireSigned_->setChecked(o.requireSigned);
        if (key_)
            hex_->setText(link::keyToHex(*key_));
        showKey(key_ ? tr("the connection's key") : QString());
    } catch (const Error& e) {
        showKey(QString());
        showError(QString::fromUtf8(e.what()));
    }
}

link::SigningOptions SigningDialog::options() const
{
    link::SigningOptions o;
    o.key = key_;
    o.requireSigned = requireSigned_->isChecked();
    return o;
}

void SigningDialog::newRandomKey()
{
    key_ = link::generateSigningKey();
    passphrase_->clear();
    hex_->setText(link::keyToHex(*key_));
    showKey(tr("a new random key (no passphrase form: copy the key file)"));
}

void SigningDialog::newPassphrase()
{
    passphrase_->setText(link::generatePassphrase());
    onPassphraseEdited(passphrase_->text());
}

void SigningDialog::clearKey()
{
    key_.reset();
    passphrase_->clear();
    hex_->clear();
    showKey(QString());
}

void SigningDialog::onPassphraseEdited(const QString& text)
{
    if (text.isEmpty()) {
        clearKey();
        return;
    }
    try {
        key_ = link::keyFromPassphrase(text);
        hex_->setText(link::keyToHex(*key_));
        showKey(tr("the passphrase"));
    } catch (const Error& e) {
        key_.reset();
        hex_->clear();
        showKey(QString());
        showError(QString::fromUtf8(e.what()));
    }
}

void SigningDialog::onHexEdited(const QString& text)
{
    passphrase_->clear();
    try {
        key_ = link::keyFromHex(text, tr("the key"));
        showKey(tr("the key typed in"));
    } catch (const Error& e) {
        key_.reset();
        showKey(QString());
        if (!text.trimmed().isEmpty())
            showError(QString::fromUtf8(e.what()));
    }
}

bool SigningDialog::saveKeyFile(const QString& path)
{
    if (!key_) {
        showError(tr("There is no key to save: generate a passphrase or a random key first."));
        return false;
    }
    try {
        link::saveSigningKeyFile(path, *key_);
        message_->setText(tr("Saved %1 (readable only by you). On the robot: parkbot-onboard --signing-key %1").arg(path));
        return true;
    } catch (const Error& e) {
        showError(QString::fromUtf8(e.what()));
        return false;
    }
}

bool SigningDialog::loadKeyFile(const QString& path)
{
    try {
        key_ = link::loadSigningKeyFile(path);
        passphrase_->clear();
        hex_->setText(link::keyToHex(*key_));
        showKey(tr("the file %1").arg(path));
        return true;
    } catch (const Error& e) {
        showError(QString::fromUtf8(e.what()));
        return false;
    }
}

void SigningDialog::showKey(const QString& origin)
{
    fingerprint_->setText(key_ ? link::keyFingerprint(*key_) : tr("none (signing off)"));
    save_->setEnabled(key_.has_value());
    message_->setStyleSheet(QString());
    message_->setText(key_ ? tr("Key from %1.").arg(origin)
                           : tr("No key: the link is not signed and anyone on it may command the robot."));
}

void SigningDialog::showError(const QString& message)
{
    message_->setStyleSheet(QStringLiteral("QLabel { background: #b71c1c; color: white; padding: 4px; font-weight: bold; }"));
    message_->setText(tr("Error: %1").arg(message));
}

} // namespace parkbot::ui::security
