#include "parkbot/perception/model_identity.hpp"

#include "parkbot/core/error.hpp"

#include <openssl/evp.h>

#include <array>

namespace parkbot::perception {

namespace {

constexpr const char* kPrefix = "model ";
constexpr const char* kHashPrefix = "sha256:";
constexpr std::size_t kHashDigitsOverMavlink = 16;

bool isLowerHex(const std::string& s)
{
    return !s.empty() && s.find_first_not_of("0123456789abcdef") == std::string::npos;
}

} // namespace

std::string sha256Hex(const std::string& bytes)
{
    std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
    unsigned int length = 0;
    if (EVP_Digest(bytes.data(), bytes.size(), digest.data(), &length, EVP_sha256(), nullptr) != 1 || length != 32)
        throw Error("model identity: OpenSSL SHA-256 failed");
    static constexpr char kHex[] = "0123456789abcdef";
    std::string out = kHashPrefix;
    for (unsigned int i = 0; i < length; ++i) {
        out += kHex[digest[i] >> 4];
        out += kHex[digest[i] & 15];
    }
    return out;
}

std::string modelStatusText(const ModelIdentity& model)
{
    std::string hash;
    if (!model.hash.empty()) {
        const std::string digits = model.hash.rfind(kHashPrefix, 0) == 0 ? model.hash.substr(7) : model.hash;
        hash = std::string(" ") + kHashPrefix + digits.substr(0, kHashDigitsOverMavlink);
    }
    const std::size_t room = kStatusTextMax - std::string(kPrefix).size() - hash.size();
    return kPrefix + model.name.substr(0, room) + hash;
}

std::optional<ModelIdentity> parseModelStatusText(const std::string& text)
{
    if (text.rfind(kPrefix, 0) != 0)
        return std::nullopt;
    const std::string rest = text.substr(std::string(kPrefix).size());
    const auto space = rest.find(' ');
    ModelIdentity id;
    id.name = rest.substr(0, space);
    if (id.name.empty())
        return std::nullopt;
    if (space != std::string::npos) {
        id.hash = rest.substr(space + 1);
        if (id.hash.rfind(kHashPrefix, 0) != 0 || !isLowerHex(id.hash.substr(7)))
            return std::nullopt;
    }
    return id;
}

} // namespace parkbot::perception
