#pragma once
// The command line of parkbot-onboard (DESIGN.md §8), parsed and checked in one place.

#include <QString>
#include <QStringList>

#include <cstdint>
#include <optional>

namespace parkbot::onboard {

struct OnboardOptions {
    bool sim = false;
    QString fieldPath;
    QString link = QStringLiteral("udp://127.0.0.1:14550");
    int trash = 10;
    int distractors = 10;
    std::uint64_t seed = 1;
    double speedUp = 1.0;      ///< simulated seconds per wall second; 0 = as fast as possible
    bool paperLocalizer = false;
    double maxSimTime_s = 7200; ///< the simulation ends here even if the mission has not
    double batteryDrain_percentPerHour = 20.0; ///< the simulated battery
    bool exitWhenDone = false;  ///< quit a few seconds after the mission is done (for scripted trials)
    /// The classifier (onboard_classifier.hpp): a model file, "default" (the shipped model) or
    /// "colour" (the colour classifier, the baseline).
    QString model = QStringLiteral("default");
    /// Camera frames per second (sim: the rendered camera; the mission speed follows it,
    /// autonomy::missionSpeedFor_mps). Default autonomy::kDefaultCameraRate_hz.
    double cameraRate_hz = 0.0; ///< 0: the default
    /// The simulated lawn's look (sim_world.hpp WorldParameters::photoGrass): "photo" (tiles of real
    /// grass photos), "flat" (the older procedural colours the colour classifier was tuned on), or
    /// "auto": flat for --model colour, photo for a learned model.
    QString simLook = QStringLiteral("auto");
    bool capsOnly = false;     ///< sim: only bottle caps as litter (small-item recall)
    /// Dataset capture (frame_capture.hpp): camera frames are saved here under the label the
    /// station sets (CAP_LABEL); empty: capture is not enabled on this robot.
    QString captureDir;
    /// Where the simulated receiver's corrections come from: the simulator's own base station, or
    /// RTCM the station relays over the link (GPS_RTCM_DATA), as on the real robot.
    bool correctionsFromLink = false;
    double truthRate_Hz = 0.0;  ///< live PARKBOT_SIM_TRUTH samples per wall second (0: only the end report)
    /// MAVLink 2 signing (docs/link.md "Signing"): the key file (64 hex digits, mode 0600); with
    /// a key the robot signs what it sends and refuses unsigned frames unless signingAllowUnsigned.
    QString signingKeyFile;
    bool signingAllowUnsigned = false;

    // Without --sim: the real drivers (docs/hardware.md).
    QString gnss;     ///< the GNSS receiver: serial:///dev/ttyACM0?baud=115200 or tcp://HOST:PORT
    QString camera;   ///< a VideoCapture device index ("0"), a video file or a stream URL
    QString actuator; ///< the actuator bridge: serial:///dev/ttyUSB1?baud=115200
};

/// Parses argv; on error returns nothing and sets *error (one line); on --help/--version sets *exitNow.
std::optional<OnboardOptions> parseOnboardOptions(const QStringList& arguments, QString* error, bool* exitNow);

} // namespace parkbot::onboard
