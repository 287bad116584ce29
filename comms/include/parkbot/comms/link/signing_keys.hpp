#pragma once
// MAVLink 2 signing keys as an operator handles them (docs/link.md "Signing"): a fresh random
// key, the passphrase form (key = SHA-256 of the ASCII passphrase, as MAVProxy's
// passphrase_to_key and Mission Planner derive it), the key file (64 hex digits and a newline,
// mode 0600) and the words that explain why a signed link does not talk. QtCore only.

#include "parkbot/comms/link/link_statistics.hpp"
#include "parkbot/comms/mavlink/signing.hpp"

#include <QString>

#include <cstdint>
#include <optional>

namespace parkbot::comms::link {

class MavlinkLink;

/// The link id each end signs with (streams are told apart by sysid/compid/link id anyway).
inline constexpr std::uint8_t kStationSigningLinkId = 1;
inline constexpr std::uint8_t kRobotSigningLinkId = 2;

/// 32 bytes from the operating system's generator (QRandomGenerator::system()).
mavlink::SigningKey generateSigningKey();
/// A random passphrase of `groups` groups of 5 characters from a 31-letter alphabet without
/// look-alikes (24.8 bits a group: 6 groups = 149 bits), e.g. "k7fq2-9xmtr-...", ASCII so every
/// tool derives the same key from it.
QString generatePassphrase(int groups = 6);
/// SHA-256 of the passphrase's ASCII bytes; throws parkbot::Error for an empty or non-ASCII
/// passphrase (other tools would encode it differently and derive another key).
mavlink::SigningKey keyFromPassphrase(const QString& passphrase);

/// 64 lower-case hex digits.
QString keyToHex(const mavlink::SigningKey& key);
/// Parses 64 hex digits (surrounding white space ignored); throws parkbot::Error naming `where`.
mavlink::SigningKey keyFromHex(const QString& hex, const QString& where);
/// A short fingerprint to compare two ends by eye: the first 4 bytes of SHA-256(key), hex.
QString keyFingerprint(const mavlink::SigningKey& key);

/// The key file: loads 64 hex digits; throws parkbot::Error naming the file for a missing
/// file, a wrong size, non-hex text or a file that group/others may read.
mavlink::SigningKey loadSigningKeyFile(const QString& path);
/// Writes the key file with mode 0600 (restricted before the key is written).
void saveSigningKeyFile(const QString& path, const mavlink::SigningKey& key);

/// What an executable's --signing-key FILE / --signing-allow-unsigned ask for.
struct SigningOptions {
    std::optional<mavlink::SigningKey> key;
    bool requireSigned = true; ///< a key without --signing-allow-unsigned refuses unsigned frames
};
/// Turns signing on for link when options carry a key (else leaves it unsigned).
void applySigning(MavlinkLink& link, const SigningOptions& options, std::uint8_t linkId);

/// The signing of a remembered connection as one plain setting value, stored beside its link
/// URL: "" (no signing), "v1:HEX:require" or "v1:HEX:allow-unsigned". The key is in it: keep
/// the settings file private to the operator (as the key file is).
QString signingSettingValue(const SigningOptions& options);
/// Parses signingSettingValue(); throws parkbot::Error naming `where` for a malformed value.
SigningOptions signingOptionsFromSetting(const QString& value, const QString& where);

/// One line on why a signed (or unsigned) link is not talking, from its statistics, or empty
/// when nothing points at signing: frames rejected for a bad signature (the keys differ),
/// unsigned frames refused (the peer has no key), or signed frames arriving on a link with no
/// key (the peer refuses what this end sends).
QString describeSigningTrouble(const LinkStats& stats, bool signingOn);

} // namespace parkbot::comms::link
