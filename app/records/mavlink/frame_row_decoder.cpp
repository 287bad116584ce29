#include "parkbot/records/mavlink/frame_row_decoder.hpp"

#include "parkbot/comms/mavlink/messages_common.hpp"
#include "parkbot/comms/mavlink/messages_parkbot.hpp"
#include "parkbot/mission/mission_state_machine.hpp"

#include <cmath>
#include <cstdio>

namespace parkbot::records::mavlink_rows {

namespace msg = comms::mavlink::msg;
template <class M> auto as(const comms::mavlink::Frame& f) { return comms::mavlink::decode<M>(f); }

namespace {

constexpr std::uint8_t kAutopilotArdupilot = 3; // MAV_AUTOPILOT_ARDUPILOTMEGA
constexpr std::uint8_t kTypeGcs = 6;            // MAV_TYPE_GCS
constexpr std::uint8_t kArmedFlag = 128;        // MAV_MODE_FLAG_SAFETY_ARMED
constexpr std::uint8_t kResultInProgress = 5;   // MAV_RESULT_IN_PROGRESS

std::string modeName(const msg::Heartbeat& hb)
{
    if (hb.autopilot == kAutopilotArdupilot) {
        // ArduPilot Rover's mode numbers (Rover/mode.h).
        switch (hb.custom_mode) {
        case 0: return "MANUAL";
        case 1: return "ACRO";
        case 3: return "STEERING";
        case 4: return "HOLD";
        case 5: return "LOITER";
        case 6: return "FOLLOW";
        case 7: return "SIMPLE";
        case 10: return "AUTO";
        case 11: return "RTL";
        case 12: return "SMART_RTL";
        case 15: return "GUIDED";
        default: return "mode " + std::to_string(hb.custom_mode);
        }
    }
    if (hb.custom_mode <= static_cast<std::uint32_t>(mission::MissionState::EStopped))
        return mission::missionStateName(static_cast<mission::MissionState>(hb.custom_mode));
    return "mode " + std::to_string(hb.custom_mode);
}

std::string pickupOutcome(std::uint8_t result)
{
    switch (result) {
    case 0: return "picked";
    case 1: return "missed";
    case 2: return "aborted";
    case 3: return "too large";
    default: return "result " + std::to_string(result);
    }
}

std::string paramsJson(const msg::CommandLong& c)
{
    char buf[256];
    std::snprintf(buf, sizeof buf, "[%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g]", double(c.param1), double(c.param2),
                  double(c.param3), double(c.param4), double(c.param5), double(c.param6), double(c.param7));
    return buf;
}

} // namespace

std::string commandName(std::uint16_t command, float param1)
{
    switch (command) {
    case 400: return param1 >= 0.5f ? "arm" : "disarm";
    case 300: return "start mission";
    case 193: return param1 >= 0.5f ? "continue" : "pause"; // MAV_CMD_DO_PAUSE_CONTINUE: 0 pause, 1 continue
    case 31010: return param1 == 2.0f ? "reset e-stop (user 1)" : "abort (user 1)";
    case 31011: // MAV_CMD_USER_2: the rake and brush by hand (docs/protocol.md)
        return param1 == 1.0f ? "rake cycle (user 2)" : param1 == 2.0f ? "brush on (user 2)" : param1 == 3.0f ? "brush off (user 2)" : "pickup hardware (user 2)";
    case 185: return "flight termination";
    case 511: return "set message interval";
    case 512: return "request message";
    case 176: return "set mode";
    default: return "MAV_CMD " + std::to_string(command);
    }
}

FrameRowDecoder::Result FrameRowDecoder::decode(const comms::mavlink::Frame& f, Direction dir, std::int64_t t_us,
                                                RowBatch& out, bool withFrames)
{
    Result result;
    if (withFrames)
        out.frames.push_back({t_us, dir, f.msgid, f.sysid, comms::mavlink::serialize(f)});

    if (dir == Direction::ToRobot) {
        if (auto c = as<msg::CommandLong>(f)) {
            if (c->confirmation == 0 || !openCommands_.count(c->command)) {
                if (commandRows_) {
                    out.commands.push_back({t_us, int(c->command), commandName(c->command, c->param1), paramsJson(*c), "station"});
                    result.durable = true;
                }
                openCommands_[c->command] = {t_us, 0};
            } else {
                ++openCommands_[c->command].resends;
            }
        }
        return result;
    }

    if (auto g = as<msg::GlobalPositionInt>(f)) {
        sawGlobalPosition_ = true;
        PoseRow p;
        p.t_us = t_us;
        p.lat_deg = g->lat * 1e-7;
        p.lon_deg = g->lon * 1e-7;
        p.alt_m = g->alt * 1e-3;
        p.heading_deg = g->hdg == 65535 ? std::nan("") : g->hdg * 0.01;
        p.speed_mps = std::hypot(double(g->vx), double(g->vy)) * 0.01;
        p.fixType = fixType_;
        p.hAcc_m = hAcc_m_;
        p.crossTrack_m = crossTrack_m_;
        if (!std::isfinite(p.heading_deg))
            p.heading_deg = 0;
        out.poses.push_back(p);
    } else if (auto r = as<msg::GpsRawInt>(f)) {
        fixType_ = r->fix_type;
        if (r->h_acc > 0)
            hAcc_m_ = r->h_acc * 1e-3;
        else if (r->eph != 65535)
            hAcc_m_ = r->eph * 0.01; // HDOP-based guess when the receiver gives no accuracy
        if (!sawGlobalPosition_ && r->fix_type >= 2 && (r->lat != 0 || r->lon != 0)) {
            PoseRow p;
            p.t_us = t_us;
            p.lat_deg = r->lat * 1e-7;
            p.lon_deg = r->lon * 1e-7;
            p.alt_m = r->alt * 1e-3;
            p.heading_deg = r->cog == 65535 ? 0.0 : r->cog * 0.01;
            p.speed_mps = r->vel == 65535 ? 0.0 : r->vel * 0.01;
            p.fixType = fixType_;
            p.hAcc_m = hAcc_m_;
            out.poses.push_back(p);
        }
    } else if (auto n = as<msg::NavControllerOutput>(f)) {
        crossTrack_m_ = n->xtrack_error;
    } else if (auto c = as<msg::ParkbotFrameClassification>(f)) {
        out.classifications.push_back({t_us, std::int64_t(c->frame_index), c->p_trash, c->moving_average, c->decision != 0,
                                       c->lat * 1e-7, c->lon * 1e-7, c->model_id});
    } else if (auto d = as<msg::ParkbotDetection>(f)) {
        out.detections.push_back({t_us, std::int64_t(d->detection_id), d->lat * 1e-7, d->lon * 1e-7, d->confidence, {}});
        out.events.push_back({t_us, "detection", 6, "detection " + std::to_string(d->detection_id) + " (p "
                                                        + std::to_string(int(std::lround(d->confidence * 100))) + " %)"});
        if (d->thumbnail_id != 0)
            result.thumbnailDetection = d->detection_id;
    } else if (auto p = as<msg::ParkbotPickupResult>(f)) {
        const std::string outcome = pickupOutcome(p->result);
        out.pickups.push_back({t_us, std::int64_t(p->detection_id), outcome, p->duration_ms * 1e-3, p->lat * 1e-7, p->lon * 1e-7});
        out.events.push_back({t_us, "pickup", p->result == 0 ? 6 : 4,
                              "pickup of detection " + std::to_string(p->detection_id) + ": " + outcome});
    } else if (auto t = as<msg::ParkbotSimTruth>(f)) {
        GroundTruthRow truth;
        truth.t_us = t_us;
        truth.source = "sim";
        truth.itemsTotal = t->items_total;
        truth.itemsCollected = t->items_collected;
        truth.drivenOver = t->items_driven_over;
        truth.detected = t->items_detected;
        truth.pickedOfDetected = t->items_picked_of_detected;
        truth.falseDetections = t->false_detections;
        truth.distractorsPicked = t->distractors_picked;
        truth.missionDuration_s = t->mission_s;
        truth.positionRms_m = t->position_rms_m;
        truth.crossTrackRms_m = t->crosstrack_rms_m;
        truth.trueLat_deg = t->lat * 1e-7;
        truth.trueLon_deg = t->lon * 1e-7;
        truth.notes = t->live ? std::string("live")
                              : std::string(kEndOfTrialNotes) + (t->mission_done ? "mission done" : "simulation ended first");
        out.groundTruth.push_back(truth);
    } else if (auto s = as<msg::Statustext>(f)) {
        // A long text's chunks make one event, at the time its last chunk came.
        for (const auto& text : statusTexts_.add(*s, static_cast<double>(t_us) * 1e-6))
            out.events.push_back({t_us, "status", text.severity, text.text});
        result.durable = true;
    } else if (auto h = as<msg::Heartbeat>(f)) {
        if (h->type != kTypeGcs) {
            const bool armed = (h->base_mode & kArmedFlag) != 0;
            const auto mode = lastMode_.find(f.sysid);
            if (mode == lastMode_.end() || mode->second != h->custom_mode) {
                out.events.push_back({t_us, "state", 6, "robot " + std::to_string(f.sysid) + ": " + modeName(*h)});
                lastMode_[f.sysid] = h->custom_mode;
                result.durable = true;
            }
            const auto was = lastArmed_.find(f.sysid);
            if (was == lastArmed_.end() ? armed : was->second != armed) {
                out.events.push_back({t_us, "state", 5, "robot " + std::to_string(f.sysid) + (armed ? ": armed" : ": disarmed")});
                result.durable = true;
            }
            lastArmed_[f.sysid] = armed;
        }
    } else if (auto a = as<msg::CommandAck>(f)) {
        if (a->result != kResultInProgress) {
            const auto open = openCommands_.find(a->command);
            CommandResultRow done;
            done.t_us = t_us;
            done.command = a->command;
            done.acked = true;
            done.result = a->result;
            if (open != openCommands_.end()) {
                done.resends = open->second.resends;
                done.latency_s = double(t_us - open->second.firstSent_us) * 1e-6;
                openCommands_.erase(open);
            }
            out.commandResults.push_back(done);
            result.durable = true;
        }
    }
    return result;
}

} // namespace parkbot::records::mavlink_rows
