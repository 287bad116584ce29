#pragma once
// MAVLink 2 message signing (https://mavlink.io/en/guide/message_signing.html): a 13-byte
// trailer of link id, 48-bit timestamp (10 us units since 2015-01-01 00:00 UTC) and the first
// 6 bytes of SHA-256(key + header + payload + CRC + link id + timestamp). SHA-256 is
// OpenSSL's. Verification rejects bad signatures, replays (a timestamp not newer than the
// last one of the same sysid/compid/link stream) and frames more than one minute older than
// the newest timestamp seen; the newest timestamp can be persisted so a restart cannot be
// replayed into. Pure C++ (no Qt).

#include "parkbot/comms/mavlink/frame.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <set>
#include <string>

namespace parkbot::comms::mavlink {

using SigningKey = std::array<std::uint8_t, 32>;

inline constexpr std::uint64_t kSigningEpochUnixS = 1420070400; ///< 2015-01-01 00:00:00 UTC
inline constexpr std::uint64_t kSigningTicksPerSecond = 100000;  ///< 10 us units
inline constexpr std::uint64_t kMaxSignatureAge = 60 * kSigningTicksPerSecond;

/// Signing timestamp (10 us since 2015-01-01) of a Unix time in microseconds; 0 for any
/// time before 2015 (a clock that was never set).
std::uint64_t signingTimestampFromUnix(std::int64_t unixTime_us);
/// Signing timestamp of the system clock now.
std::uint64_t signingTimestampNow();
/// The key Mission Planner and node-mavlink derive from a passphrase: SHA-256(passphrase).
SigningKey keyFromPassphrase(const std::string& passphrase);
SigningKey sha256(const std::uint8_t* data, std::size_t n);

/// Key files hold 64 hex digits. loadKeyFile refuses a file that group or others may read
/// (like ssh does) and throws parkbot::Error naming the file; saveKeyFile creates it with
/// mode 0600.
SigningKey loadKeyFile(const std::string& path);
void saveKeyFile(const std::string& path, const SigningKey& key);

/// The 6 signature bytes over a frame whose signature trailer has link id and timestamp set.
std::array<std::uint8_t, 6> computeSignature(const SigningKey& key, const Frame& frame);

class Signer {
public:
    Signer(const SigningKey& key, std::uint8_t linkId) : key_(key), linkId_(linkId) {}
    /// Sets the signed flag, recomputes the checksum (it covers the flag) and signs.
    /// Timestamps strictly increase even when the clock does not.
    void sign(Frame& frame, std::uint8_t crcExtra);
    /// Signs with exactly this timestamp (10 us since 2015), e.g. to reproduce another
    /// signer's frame byte for byte; later sign() calls stay above it.
    void signAt(Frame& frame, std::uint8_t crcExtra, std::uint64_t timestamp);
    std::uint8_t linkId() const { return linkId_; }
    /// For tests and restarts: the next timestamp is at least t + 1.
    void setLastTimestamp(std::uint64_t t) { last_ = t; }
    std::uint64_t lastTimestamp() const { return last_; }

private:
    SigningKey key_;
    std::uint8_t linkId_;
    std::uint64_t last_ = 0;
};

enum class SignatureCheck { Accepted, Unsigned, BadSignature, Replayed, TooOld };
const char* signatureCheckName(SignatureCheck check);

class SignatureVerifier {
public:
    explicit SignatureVerifier(const SigningKey& key) : key_(key) {}

    /// Checks frame against key and replay state at local time nowTimestamp (10 us since
    /// 2015); an accepted frame advances its stream. Unsigned frames are Unsigned: the
    /// caller decides (see acceptUnsigned).
    SignatureCheck check(const Frame& frame, std::uint64_t nowTimestamp = signingTimestampNow());
    /// Signed-only mode is acceptUnsigned == false (the default).
    bool accepts(const Frame& frame, std::uint64_t nowTimestamp = signingTimestampNow());
    void setAcceptUnsigned(bool accept) { acceptUnsigned_ = accept; }
    /// Ids accepted unsigned even in signed-only mode. By default RADIO_STATUS (109), which
    /// SiK radios inject without a key (ArduPilot accepts it unsigned too); clear to refuse it.
    void setUnsignedAllowed(std::set<std::uint32_t> ids) { unsignedAllowed_ = std::move(ids); }
    const std::set<std::uint32_t>& unsignedAllowed() const { return unsignedAllowed_; }

    /// Newest accepted timestamp; persist it (saveTimestamp) and restore after a restart.
    std::uint64_t newestTimestamp() const { return newest_; }
    void restoreNewestTimestamp(std::uint64_t t) { newest_ = std::max(newest_, t); }

    std::uint64_t rejected() const { return rejected_; }
    /// Last accepted timestamp of the stream (sysid, compid, link id); 0 when none yet.
    std::uint64_t streamTimestamp(std::uint8_t sysid, std::uint8_t compid, std::uint8_t linkId) const;

    /// Persists the replay state (newest timestamp and every stream's last timestamp) as
    /// text, written to a temporary file and renamed so a crash never leaves half a file.
    /// After a restart, loadState() makes every frame accepted up to the save a replay.
    /// Only frames accepted after the last save stay replayable, and only while they are
    /// less than a minute old: save every few seconds and at shutdown. Throws
    /// parkbot::Error naming the file.
    void saveState(const std::string& path) const;
    /// Restores what saveState() wrote; an absent file is a first start (nothing restored).
    /// A malformed file throws parkbot::Error naming the file and line.
    void loadState(const std::string& path);

private:
    SigningKey key_;
    bool acceptUnsigned_ = false;
    std::set<std::uint32_t> unsignedAllowed_{109};
    std::uint64_t newest_ = 0;
    std::uint64_t rejected_ = 0;
    std::map<std::uint32_t, std::uint64_t> streams_; ///< sysid<<16 | compid<<8 | link id
};

/// Timestamp persistence: one decimal number in a text file. load returns 0 when absent.
std::uint64_t loadTimestamp(const std::string& path);
void saveTimestamp(const std::string& path, std::uint64_t timestamp);

} // namespace parkbot::comms::mavlink
