#pragma once
// Which classifier a robot runs, as the trial records and the station name it: the model's
// name and the SHA-256 of its ONNX bytes ("colour" and no hash for the colour classifier).
// Over MAVLink the robot says it in one STATUSTEXT (docs/protocol.md "Model report"):
//   "model parkbot-default sha256:0123456789abcdef"   (the first 16 hex digits of the hash)

#include "parkbot/core_export.hpp"

#include <optional>
#include <string>

namespace parkbot::perception {

struct ModelIdentity {
    std::string name; ///< the card's name, or "colour"
    std::string hash; ///< "sha256:<64 hex digits>" (or a 16-digit prefix when heard over MAVLink); empty for colour
    /// "parkbot-default sha256:ab12..." or "colour": the trial row's model_version.
    std::string describe() const { return hash.empty() ? name : name + " " + hash; }
    bool operator==(const ModelIdentity&) const = default;
};

/// "sha256:" + the lowercase hex SHA-256 of bytes.
PARKBOT_CORE_EXPORT std::string sha256Hex(const std::string& bytes);

/// Longest STATUSTEXT payload (MAVLink 2 STATUSTEXT.text).
inline constexpr std::size_t kStatusTextMax = 50;
/// The STATUSTEXT a robot sends to name its model (<= 50 characters: a long name is cut).
PARKBOT_CORE_EXPORT std::string modelStatusText(const ModelIdentity& model);
/// The identity in such a STATUSTEXT, or nothing for any other text.
PARKBOT_CORE_EXPORT std::optional<ModelIdentity> parseModelStatusText(const std::string& text);

} // namespace parkbot::perception
