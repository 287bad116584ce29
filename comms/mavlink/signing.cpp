#include "parkbot/comms/mavlink/signing.hpp"

#include "parkbot/core/error.hpp"

#include <openssl/evp.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

namespace parkbot::comms::mavlink {

namespace {

std::uint32_t streamKey(std::uint8_t sysid, std::uint8_t compid, std::uint8_t linkId)
{
    return (static_cast<std::uint32_t>(sysid) << 16) | (static_cast<std::uint32_t>(compid) << 8) | linkId;
}

/// Writes text to path through a temporary file and a rename (atomic on POSIX).
void writeAtomically(const std::string& path, const std::string& text, const char* what)
{
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::trunc);
        out << text;
        out.flush();
        if (!out)
            throw Error(std::string(what) + " '" + tmp + "': write failed");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec)
        throw Error(std::string(what) + " '" + path + "': " + ec.message());
}

} // namespace

std::uint64_t signingTimestampFromUnix(std::int64_t unixTime_us)
{
    // A robot without a real-time clock boots in 1970: that is "no time", not a wrapped
    // unsigned value far in the future (which would make every frame look a minute old).
    const auto epoch_us = static_cast<std::int64_t>(kSigningEpochUnixS) * 1000000;
    if (unixTime_us <= epoch_us)
        return 0;
    return static_cast<std::uint64_t>(unixTime_us - epoch_us) / 10;
}

std::uint64_t signingTimestampNow()
{
    return signingTimestampFromUnix(std::chrono::duration_cast<std::chrono::microseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

SigningKey sha256(const std::uint8_t* data, std::size_t n)
{
    SigningKey out{};
    unsigned int length = 0;
    if (EVP_Digest(data, n, out.data(), &length, EVP_sha256(), nullptr) != 1 || length != out.size())
        throw Error("mavlink signing: OpenSSL SHA-256 failed");
    return out;
}

SigningKey keyFromPassphrase(const std::string& passphrase)
{
    return sha256(reinterpret_cast<const std::uint8_t*>(passphrase.data()), passphrase.size());
}

SigningKey loadKeyFile(const std::string& path)
{
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0)
        throw Error("signing key file '" + path + "': cannot be read");
    if (st.st_mode & (S_IRWXG | S_IRWXO))
        throw Error("signing key file '" + path + "': readable by group or others (chmod 600 it)");
    std::ifstream in(path);
    std::string hex;
    std::string extra;
    in >> hex >> extra;
    if (!extra.empty())
        throw Error("signing key file '" + path + "': expected only 64 hex digits, found more after them");
    if (hex.size() != 64)
        throw Error("signing key file '" + path + "': expected 64 hex digits, found " + std::to_string(hex.size())
                    + " characters");
    SigningKey key{};
    for (std::size_t i = 0; i < key.size(); ++i) {
        const std::string byte = hex.substr(2 * i, 2);
        std::size_t used = 0;
        unsigned long v = 0;
        try {
            v = std::stoul(byte, &used, 16);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != 2)
            throw Error("signing key file '" + path + "': '" + byte + "' at character " + std::to_string(2 * i + 1)
                        + " is not hex");
        key[i] = static_cast<std::uint8_t>(v);
    }
    return key;
}

void saveKeyFile(const std::string& path, const SigningKey& key)
{
    namespace fs = std::filesystem;
    {
        std::ofstream touch(path, std::ios::trunc);
        if (!touch)
            throw Error("signing key file '" + path + "': cannot be written");
    }
    // Restrict before the key is written, so it is never readable by others.
    fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);
    std::ofstream out(path, std::ios::trunc);
    static const char* digits = "0123456789abcdef";
    for (std::uint8_t b : key)
        out << digits[b >> 4] << digits[b & 0xF];
    out << '\n';
    if (!out)
        throw Error("signing key file '" + path + "': write failed");
}

std::array<std::uint8_t, 6> computeSignature(const SigningKey& key, const Frame& frame)
{
    std::vector<std::uint8_t> bytes = serialize(frame);
    std::vector<std::uint8_t> input(key.begin(), key.end());
    // Everything up to and including the timestamp: the frame minus the 6 signature bytes.
    input.insert(input.end(), bytes.begin(), bytes.end() - 6);
    const SigningKey digest = sha256(input.data(), input.size());
    std::array<std::uint8_t, 6> out{};
    std::copy(digest.begin(), digest.begin() + 6, out.begin());
    return out;
}

void Signer::sign(Frame& frame, std::uint8_t crcExtra)
{
    // Strictly increasing even when the clock stands still or steps back.
    signAt(frame, crcExtra, std::max(signingTimestampNow(), last_ + 1));
}

void Signer::signAt(Frame& frame, std::uint8_t crcExtra, std::uint64_t timestamp)
{
    frame.version = 2;
    frame.incompatFlags |= kIncompatSigned;
    frame.checksum = computeChecksum(frame, crcExtra);
    last_ = std::max(last_, timestamp);
    frame.signature[0] = linkId_;
    for (int i = 0; i < 6; ++i)
        frame.signature[static_cast<std::size_t>(1 + i)] = static_cast<std::uint8_t>((timestamp >> (8 * i)) & 0xFF);
    const auto sig = computeSignature(key_, frame);
    std::copy(sig.begin(), sig.end(), frame.signature.begin() + 7);
}

const char* signatureCheckName(SignatureCheck check)
{
    switch (check) {
    case SignatureCheck::Accepted: return "accepted";
    case SignatureCheck::Unsigned: return "unsigned";
    case SignatureCheck::BadSignature: return "bad signature";
    case SignatureCheck::Replayed: return "replayed";
    case SignatureCheck::TooOld: return "too old";
    }
    return "?";
}

SignatureCheck SignatureVerifier::check(const Frame& frame, std::uint64_t nowTimestamp)
{
    if (!frame.isSigned())
        return SignatureCheck::Unsigned;
    const auto expected = computeSignature(key_, frame);
    if (!std::equal(expected.begin(), expected.end(), frame.signature.begin() + 7))
        return SignatureCheck::BadSignature;
    const std::uint64_t t = frame.signatureTimestamp();
    const std::uint64_t local = std::max(nowTimestamp, newest_);
    if (t + kMaxSignatureAge < local)
        return SignatureCheck::TooOld;
    const std::uint32_t stream = streamKey(frame.sysid, frame.compid, frame.signatureLinkId());
    const auto it = streams_.find(stream);
    if (it != streams_.end() && t <= it->second)
        return SignatureCheck::Replayed;
    streams_[stream] = t;
    newest_ = std::max(newest_, t);
    return SignatureCheck::Accepted;
}

bool SignatureVerifier::accepts(const Frame& frame, std::uint64_t nowTimestamp)
{
    const SignatureCheck c = check(frame, nowTimestamp);
    const bool ok = c == SignatureCheck::Accepted
                 || (c == SignatureCheck::Unsigned && (acceptUnsigned_ || unsignedAllowed_.count(frame.msgid) > 0));
    if (!ok)
        ++rejected_;
    return ok;
}


std::uint64_t SignatureVerifier::streamTimestamp(std::uint8_t sysid, std::uint8_t compid, std::uint8_t linkId) const
{
    const auto it = streams_.find(streamKey(sysid, compid, linkId));
    return it == streams_.end() ? 0 : it->second;
}

void SignatureVerifier::saveState(const std::string& path) const
{
    // One "newest T" line, then "stream SYSID COMPID LINK T" per stream.
    std::ostringstream text;
    text << "parkbot-signing-state 1\nnewest " << newest_ << '\n';
    for (const auto& [key, t] : streams_)
        text << "stream " << (key >> 16) << ' ' << ((key >> 8) & 0xFF) << ' ' << (key & 0xFF) << ' ' << t << '\n';
    writeAtomically(path, text.str(), "signing state file");
}

void SignatureVerifier::loadState(const std::string& path)
{
    std::ifstream in(path);
    if (!in)
        return; // first start
    std::string line;
    int lineNo = 0;
    auto bad = [&](const std::string& why) {
        return Error("signing state file '" + path + "' line " + std::to_string(lineNo) + ": " + why);
    };
    std::map<std::uint32_t, std::uint64_t> streams;
    std::uint64_t newest = 0;
    bool header = false;
    while (std::getline(in, line)) {
        ++lineNo;
        std::istringstream words(line);
        std::string kind;
        if (!(words >> kind))
            continue;
        if (!header) {
            int version = 0;
            if (kind != "parkbot-signing-state" || !(words >> version) || version != 1)
                throw bad("not a Parkbot signing state file (version 1)");
            header = true;
        } else if (kind == "newest") {
            if (!(words >> newest))
                throw bad("expected 'newest TIMESTAMP'");
        } else if (kind == "stream") {
            unsigned sysid = 0, compid = 0, link = 0;
            std::uint64_t t = 0;
            if (!(words >> sysid >> compid >> link >> t) || sysid > 255 || compid > 255 || link > 255)
                throw bad("expected 'stream SYSID COMPID LINK TIMESTAMP' with ids 0..255");
            streams[streamKey(static_cast<std::uint8_t>(sysid), static_cast<std::uint8_t>(compid),
                              static_cast<std::uint8_t>(link))] = t;
        } else {
            throw bad("unknown entry '" + kind + "'");
        }
        std::string extra;
        if (words >> extra)
            throw bad("unexpected '" + extra + "'");
    }
    if (!header)
        throw bad("empty file");
    for (const auto& [key, t] : streams)
        streams_[key] = std::max(streams_[key], t);
    newest_ = std::max(newest_, newest);
}

std::uint64_t loadTimestamp(const std::string& path)
{
    std::ifstream in(path);
    if (!in)
        return 0;
    std::string text;
    in >> text;
    std::string extra;
    in >> extra;
    const bool digits = !text.empty() && text.size() <= 19
                     && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!digits || !extra.empty())
        throw Error("signing timestamp file '" + path + "': expected one decimal number, found '" + text
                    + (extra.empty() ? "" : " " + extra) + "'");
    return std::stoull(text);
}

void saveTimestamp(const std::string& path, std::uint64_t timestamp)
{
    // Write then rename, so a crash never leaves a truncated file (which would read as 0).
    writeAtomically(path, std::to_string(timestamp) + "\n", "signing timestamp file");
}

} // namespace parkbot::comms::mavlink
