#pragma once
// Parameter protocol (PARAM_REQUEST_LIST / PARAM_REQUEST_READ / PARAM_SET / PARAM_VALUE).
// ParamServer on the robot holds named float values (names up to 16 characters, MAVLink
// param types) with a range each, answers list and read requests, and applies a PARAM_SET
// only inside its range, always answering with the value it now holds (MAVLink's rule:
// the echo tells the station whether the set took). ParamClient on the station fetches the
// whole list (re-reading missing indices by index) and sets values with resends; every
// call ends with one result.

#include "parkbot/comms/mavlink/frame.hpp"
#include "parkbot/comms/mavlink/messages_common.hpp"

#include <QElapsedTimer>
#include <QObject>
#include <QString>

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

class QTimer;

namespace parkbot::comms::link {
class MavlinkLink;
}

namespace parkbot::comms::vehicle {

/// MAV_PARAM_TYPE values used here.
inline constexpr std::uint8_t kParamUint8 = 1;
inline constexpr std::uint8_t kParamInt32 = 6;
inline constexpr std::uint8_t kParamReal32 = 9;

struct Parameter {
    std::string name; ///< <= 16 characters
    float value = 0;
    std::uint8_t type = kParamReal32;
    float min = -3.4e38f, max = 3.4e38f;
};

class ParamServer : public QObject {
    Q_OBJECT
public:
    static constexpr int kBurst = 10;        ///< PARAM_VALUEs per tick when listing
    static constexpr int kBurstInterval_ms = 20;

    explicit ParamServer(link::MavlinkLink& link, QObject* parent = nullptr);
    /// Adds a parameter; throws parkbot::Error for a name over 16 characters or a duplicate.
    void add(Parameter p);
    std::optional<float> value(const std::string& name) const;
    /// The robot changes one of its own parameters (e.g. a capture that stopped by itself) and
    /// tells the station with a PARAM_VALUE; false for an unknown name or a value out of range.
    /// No changed() signal: that is for the station's sets.
    bool setOwn(const std::string& name, float value);
    int count() const { return static_cast<int>(params_.size()); }

signals:
    void changed(const QString& name, float value);
    /// A PARAM_SET that was refused (unknown name or out of range), for the operator log.
    void refused(const QString& message);

private:
    void onFrame(const mavlink::Frame& frame);
    void sendValue(std::size_t index);
    void pump();

    link::MavlinkLink& link_;
    std::vector<Parameter> params_;
    std::map<std::string, std::size_t> byName_;
    std::size_t listNext_ = 0;
    bool listing_ = false;
    QTimer* pump_ = nullptr;
};

struct ParamResult {
    bool ok = false;
    QString error;
    std::vector<Parameter> values; ///< fetchAll: by index; set/read: the one value
};

class ParamClient : public QObject {
    Q_OBJECT
public:
    struct Options {
        int timeout_ms = 300;
        int maxRetries = 10;
    };
    using Callback = std::function<void(const ParamResult&)>;

    ParamClient(link::MavlinkLink& link, std::uint8_t targetSystem, std::uint8_t targetComponent, Options options,
                QObject* parent = nullptr);
    ParamClient(link::MavlinkLink& link, std::uint8_t targetSystem, std::uint8_t targetComponent, QObject* parent = nullptr)
        : ParamClient(link, targetSystem, targetComponent, Options{}, parent)
    {
    }
    /// One operation at a time; false (and done called with an error) when busy.
    bool fetchAll(Callback done);
    bool set(const std::string& name, float value, std::uint8_t type, Callback done);
    /// One parameter by name (PARAM_REQUEST_READ); a name the robot does not have gets no answer,
    /// so it fails after the retries (maxRetries; -1: the options').
    bool read(const std::string& name, Callback done, int maxRetries = -1);
    bool busy() const { return op_ != Op::None; }

private:
    enum class Op { None, List, Set, Read };
    void onFrame(const mavlink::Frame& frame);
    void tick();
    void finish(bool ok, QString error);
    bool refuse(const Callback& done);

    link::MavlinkLink& link_;
    std::uint8_t targetSystem_, targetComponent_;
    Options options_;
    QTimer* ticker_ = nullptr;
    Op op_ = Op::None;
    Callback done_;
    int retries_ = 0;
    int maxRetries_ = 0; ///< this operation's
    QElapsedTimer activity_;
    // List
    int count_ = -1;
    std::map<int, Parameter> got_;
    // Set and Read (its name only)
    Parameter wanted_;
};

} // namespace parkbot::comms::vehicle
