#pragma once
// Test harness for the link tests: a station link listening on a free UDP port and a robot
// link sending to it, directly or through the seeded relay (tests/tools/udp_relay.hpp).
// Real sockets and real worker threads throughout.

#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/link/udp_transport.hpp"
#include "parkbot/comms/mavlink/messages_common.hpp"
#include "parkbot/comms/vehicle/mav_enums.hpp"
#include "udp_relay.hpp"

#include <QTest>
#include <QUdpSocket>

#include <memory>

namespace parkbot::test {

/// A UDP port free right now on the loopback interface.
inline quint16 freeUdpPort() { return comms::link::UdpTransport::freeLoopbackPort(); }

struct LinkPair {
    std::unique_ptr<comms::link::MavlinkLink> station;
    std::unique_ptr<comms::link::MavlinkLink> robot;
    std::unique_ptr<RelayThread> relay;
    quint16 stationPort = 0;

    /// Direct (no relay) when impairments are null.
    explicit LinkPair(const Impairments* toStation = nullptr, const Impairments* toRobot = nullptr, std::uint64_t seed = 1)
    {
        using namespace comms;
        stationPort = freeUdpPort();
        station = std::make_unique<link::MavlinkLink>(std::make_unique<link::UdpTransport>(QString(), stationPort),
                                                      vehicle::kStationSysid, vehicle::kStationCompid);
        quint16 robotTarget = stationPort;
        if (toStation && toRobot) {
            relay = std::make_unique<RelayThread>(0, QHostAddress::LocalHost, stationPort, *toStation, *toRobot, seed);
            QVERIFY(relay->started());
            robotTarget = relay->relay().port();
        }
        robot = std::make_unique<link::MavlinkLink>(
            std::make_unique<link::UdpTransport>(QStringLiteral("127.0.0.1"), robotTarget), vehicle::kRobotSysid,
            vehicle::kRobotCompid);
        station->start();
        robot->start();
    }

    /// Lets the station learn the robot's address (UDP: it answers whoever talked to it):
    /// the robot sends heartbeats until the station has heard one.
    bool introduce(int timeout_ms = 5000)
    {
        bool heard = false;
        auto c = QObject::connect(station.get(), &comms::link::MavlinkLink::frameReceived,
                                  [&](const comms::mavlink::Frame& f) { heard = heard || f.msgid == 0; });
        comms::mavlink::msg::Heartbeat hb;
        hb.type = comms::vehicle::kMavTypeGroundRover;
        const bool ok = QTest::qWaitFor(
            [&] {
                robot->send(hb);
                QTest::qWait(20);
                return heard;
            },
            timeout_ms);
        QObject::disconnect(c);
        return ok;
    }

    /// Appends every STATUSTEXT the station hears to texts (which must outlive the link).
    void collectRobotTexts(QStringList& texts)
    {
        QObject::connect(station.get(), &comms::link::MavlinkLink::frameReceived, [&texts](const comms::mavlink::Frame& f) {
            if (auto t = comms::mavlink::decode<comms::mavlink::msg::Statustext>(f))
                texts << QString::fromUtf8(t->text.data(), int(qstrnlen(t->text.data(), uint(t->text.size()))));
        });
    }
};

} // namespace parkbot::test
