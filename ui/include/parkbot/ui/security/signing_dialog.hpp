#pragma once
// The operator's MAVLink signing key: create one (random, or from a passphrase that can be typed
// on the robot or into Mission Planner / MAVProxy: key = SHA-256 of the passphrase), see it in
// hex with a short fingerprint to compare both ends by eye, save it as the key file that goes on
// the robot (parkbot-onboard --signing-key FILE), and attach it to the connection. The key
// functions are comms/link/signing_keys.hpp; this dialog only shows and asks.

#include "parkbot/comms/link/signing_keys.hpp"

#include <QDialog>

#include <optional>

class QCheckBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace parkbot::ui::security {

class SigningDialog : public QDialog {
    Q_OBJECT
public:
    /// current: the connection's signing setting (comms::link::signingSettingValue), "" for none.
    explicit SigningDialog(const QString& current = {}, QWidget* parent = nullptr);

    /// The key shown now (nullopt: none, or the text is not a valid key).
    std::optional<comms::mavlink::SigningKey> key() const { return key_; }
    comms::link::SigningOptions options() const;
    /// What to store with the connection URL ("" when signing is off).
    QString settingValue() const { return comms::link::signingSettingValue(options()); }

    /// Writes the key file (mode 0600); false with the reason shown in the dialog.
    bool saveKeyFile(const QString& path);
    /// Reads a key file; false with the reason shown.
    bool loadKeyFile(const QString& path);

public slots:
    void newRandomKey();
    void newPassphrase();
    /// Turns signing off for the connection (the dialog's "No signing").
    void clearKey();

signals:
    /// Accepted: attach these options to the connection (settingValue() to store).
    void signingChosen(const QString& settingValue);

private:
    void onPassphraseEdited(const QString& text);
    void onHexEdited(const QString& text);
    void showKey(const QString& origin);
    void showError(const QString& message);

    std::optional<comms::mavlink::SigningKey> key_;
    QLineEdit* passphrase_ = nullptr;
    QLineEdit* hex_ = nullptr;
    QLabel* fingerprint_ = nullptr;
    QLabel* message_ = nullptr;
    QCheckBox* requireSigned_ = nullptr;
    QPushButton* save_ = nullptr;
    QPushButton* attach_ = nullptr;
};

} // namespace parkbot::ui::security
