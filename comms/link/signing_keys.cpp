#include "parkbot/comms/link/signing_keys.hpp"

#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/core/error.hpp"

#include <QRandomGenerator>
#include <QStringList>

namespace parkbot::comms::link {

namespace {
// 31 letters and digits without the 0/o, 1/l/i look-alikes: a passphrase read off a
// screen and typed on the robot survives the trip.
constexpr char kPassphraseAlphabet[] = "abcdefghjkmnpqrstuvwxyz23456789";
constexpr int kAlphabetSize = sizeof(kPassphraseAlphabet) - 1;
static_assert(kAlphabetSize == 31, "passphrase alphabet");
} // namespace

mavlink::SigningKey generateSigningKey()
{
    mavlink::SigningKey key{};
    std::array<quint32, 8> words{};
    QRandomGenerator::system()->fillRange(words.data(), static_cast<qsizetype>(words.size()));
    for (std::size_t i = 0; i < key.size(); ++i)
        key[i] = static_cast<std::uint8_t>(words[i / 4] >> (8 * (i % 4)));
    return key;
}

QString generatePassphrase(int groups)
{
    if (groups < 1)
        throw Error("signing passphrase: at least one group of characters");
    QString out;
    for (int g = 0; g < groups; ++g) {
        if (g > 0)
            out += QLatin1Char('-');
        for (int i = 0; i < 5; ++i)
            out += QLatin1Char(kPassphraseAlphabet[QRandomGenerator::system()->bounded(kAlphabetSize)]);
    }
    return out;
}

mavlink::SigningKey keyFromPassphrase(const QString& passphrase)
{
    if (passphrase.isEmpty())
        throw Error("signing passphrase: empty");
    for (qsizetype i = 0; i < passphrase.size(); ++i)
        if (passphrase[i].unicode() > 126 || passphrase[i].unicode() < 32)
            throw Error("signing passphrase: character " + std::to_string(i + 1)
                        + " is not printable ASCII (other tools would derive another key from it)");
    return mavlink::keyFromPassphrase(passphrase.toStdString());
}

QString keyToHex(const mavlink::SigningKey& key)
{
    return QString::fromLatin1(QByteArray(reinterpret_cast<const char*>(key.data()), static_cast<qsizetype>(key.size())).toHex());
}

mavlink::SigningKey keyFromHex(const QString& hex, const QString& where)
{
    const QString text = hex.trimmed();
    if (text.size() != 64)
        throw Error(where.toStdString() + ": expected 64 hex digits (a 32-byte key), found "
                    + std::to_string(text.size()) + " characters");
    mavlink::SigningKey key{};
    for (int i = 0; i < 32; ++i) {
        bool ok = false;
        const unsigned v = text.mid(2 * i, 2).toUInt(&ok, 16);
        if (!ok)
            throw Error(where.toStdString() + ": '" + text.mid(2 * i, 2).toStdString() + "' at character "
                        + std::to_string(2 * i + 1) + " is not hex");
        key[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v);
    }
    return key;
}

QString keyFingerprint(const mavlink::SigningKey& key)
{
    const mavlink::SigningKey digest = mavlink::sha256(key.data(), key.size());
    return QString::fromLatin1(QByteArray(reinterpret_cast<const char*>(digest.data()), 4).toHex());
}

mavlink::SigningKey loadSigningKeyFile(const QString& path)
{
    return mavlink::loadKeyFile(path.toStdString());
}

void saveSigningKeyFile(const QString& path, const mavlink::SigningKey& key)
{
    mavlink::saveKeyFile(path.toStdString(), key);
}

void applySigning(MavlinkLink& link, const SigningOptions& options, std::uint8_t linkId)
{
    if (options.key)
        link.setSigning(*options.key, linkId, options.requireSigned);
}

QString signingSettingValue(const SigningOptions& options)
{
    if (!options.key)
        return {};
    return QStringLiteral("v1:%1:%2")
        .arg(keyToHex(*options.key), options.requireSigned ? QStringLiteral("require") : QStringLiteral("allow-unsigned"));
}

SigningOptions signingOptionsFromSetting(const QString& value, const QString& where)
{
    SigningOptions o;
    if (value.trimmed().isEmpty())
        return o;
    const QStringList parts = value.trimmed().split(QLatin1Char(':'));
    if (parts.size() != 3 || parts[0] != QLatin1String("v1")
        || (parts[2] != QLatin1String("require") && parts[2] != QLatin1String("allow-unsigned")))
        throw Error(where.toStdString() + ": expected 'v1:<64 hex digits>:require' or 'v1:<64 hex digits>:allow-unsigned'");
    o.key = keyFromHex(parts[1], where);
    o.requireSigned = parts[2] == QLatin1String("require");
    return o;
}

QString describeSigningTrouble(const LinkStats& stats, bool signingOn)
{
    if (stats.rejectedBadSignature > 0)
        return QStringLiteral("%1 frames from the robot were rejected for a bad signature: its signing key differs "
                              "from this one")
            .arg(stats.rejectedBadSignature);
    if (stats.rejectedUnsigned > 0)
        return QStringLiteral("%1 unsigned frames were rejected: the other end has no signing key (give it the same "
                              "--signing-key, or relax this end with --signing-allow-unsigned)")
            .arg(stats.rejectedUnsigned);
    if (stats.rejectedReplayed > 0)
        return QStringLiteral("%1 frames were rejected as replayed or too old (a clock far off, or a replay)")
            .arg(stats.rejectedReplayed);
    if (!signingOn && stats.signedFramesIn > 0)
        return QStringLiteral("the robot signs its frames but this end has no signing key, so the robot refuses what "
                              "it sends (give --signing-key with the robot's key)");
    return {};
}

} // namespace parkbot::comms::link
