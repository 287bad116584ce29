#include "parkbot/comms/station/demo_controller.hpp"

#include "parkbot/autonomy/autonomy.hpp"
#include "parkbot/comms/link/udp_transport.hpp"
#include "parkbot/comms/station/connection_manager.hpp"
#include "parkbot/comms/station/run_controller.hpp"
#include "parkbot/core/error.hpp"
#include "parkbot/field/field_io.hpp"

#include <QDir>
#include <QFileInfo>

#include <algorithm>
#include <cmath>

namespace parkbot::comms::station {

namespace {
constexpr double kMissionSpeed_mps = 0.2;
constexpr double kPickupAllowance_s = 40.0; ///< per trash item (cycle plus the slow approach)
} // namespace

QString defaultDemoField()
{
    QString data = qEnvironmentVariable("PARKBOT_SHARED_DATA");
    if (data.isEmpty())
        data = QStringLiteral("/work/shared/data");
    return QDir(data).filePath(QStringLiteral("fields/paper-trial-field.geojson"));
}

double suggestedSpeedUp(double pathLength_m, int trash, double targetWall_s)
{
    const double sim_s = pathLength_m / kMissionSpeed_mps + std::max(0, trash) * kPickupAllowance_s;
    return std::max(1.0, std::ceil(sim_s / std::max(1.0, targetWall_s)));
}

DemoController::DemoController(ConnectionManager& connection, RunController& run, DemoOptions options, QObject* parent)
    : QObject(parent)
    , connection_(connection)
    , run_(run)
    , options_(std::move(options))
{
    if (options_.fieldPath.isEmpty())
        options_.fieldPath = defaultDemoField();
}

DemoController::~DemoController() { stop(); }

qint64 DemoController::robotProcessId() const
{
    return robot_ ? robot_->processId() : 0;
}

void DemoController::fail(const QString& why)
{
    if (done_)
        return;
    done_ = true;
    emit failed(why);
}

void DemoController::start()
{
    if (started_)
        return;
    started_ = true;
    try {
        const auto loaded = loadFieldFile(options_.fieldPath.toStdString());
        if (!loaded.ok() || loaded.fields.empty()) {
            QString why = tr("no field");
            for (const Problem& p : loaded.problems)
                if (p.severity == Severity::Error) {
                    why = QString::fromStdString(describe(p));
                    break;
                }
            return fail(tr("%1: %2").arg(options_.fieldPath, why));
        }
        field_ = std::make_unique<Field>(loaded.fields.front());
    } catch (const Error& e) {
        return fail(tr("%1: %2").arg(options_.fieldPath, QString::fromUtf8(e.what())));
    }
    QString error;
    if (!run_.setField(*field_, options_.params ? *options_.params : autonomy::defaultMissionPlanner(), &error))
        return fail(tr("cannot plan %1: %2").arg(options_.fieldPath, error));
    emit fieldLoaded(options_.fieldPath);
    speedUp_ = options_.speedUp > 0 ? options_.speedUp
                                     : suggestedSpeedUp(run_.stationPlan()->report.length_m, options_.trash, options_.targetWall_s);

    const quint16 port = link::UdpTransport::freeLoopbackPort();
    if (!connection_.connectTo(QStringLiteral("udp://:%1").arg(port), ConnectionManager::Remember::No))
        return fail(tr("cannot listen on loopback port %1").arg(port));

    OnboardSimOptions sim;
    sim.fieldPath = QFileInfo(options_.fieldPath).absoluteFilePath();
    sim.trash = options_.trash;
    sim.seed = options_.seed;
    sim.speedUp = speedUp_;
    sim.exitWhenDone = false; // the operator stays in control after the mission
    sim.executable = options_.onboardExecutable;
    if (options_.truthRate_Hz > 0)
        sim.extraArguments << QStringLiteral("--truth-rate") << QString::number(options_.truthRate_Hz);
    robot_ = std::make_unique<OnboardProcess>(sim);
    connect(robot_.get(), &OnboardProcess::stderrLine, this, [this](const QString& l) { emit progress(QStringLiteral("onboard| ") + l); });
    connect(robot_.get(), &OnboardProcess::exited, this, [this](int code, const QString& why) {
        if (!done_)
            return fail(why);
        emit robotExited(code, why);
    });

    // The robot appears -> upload -> digests agree -> arm -> start -> the operator's.
    connections_ << connect(&connection_, &ConnectionManager::activeVehicleChanged, this, [this](vehicle::VehicleSession* v) {
        if (!v || done_)
            return;
        emit progress(tr("robot %1 found, uploading the field").arg(v->sysid()));
        run_.upload();
    });
    connections_ << connect(&run_, &RunController::commandChanged, this,
                            [this](const QString& key, int state, int, double, const QString& detail) {
                                if (done_)
                                    return;
                                const auto s = static_cast<RunController::CommandState>(state);
                                if (s == RunController::CommandState::Failed)
                                    return fail(tr("%1 failed: %2").arg(key, detail));
                                if (s != RunController::CommandState::Acknowledged)
                                    return;
                                if (key == QStringLiteral("upload"))
                                    run_.arm();
                                else if (key == QStringLiteral("arm"))
                                    run_.start();
                                else if (key == QStringLiteral("start")) {
                                    done_ = true;
                                    emit progress(tr("demo running at %1x: the operator is in control").arg(speedUp_));
                                    emit running();
                                }
                            });
    robot_->start(port);
    emit progress(tr("started %1").arg(robot_->commandLine()));
}

void DemoController::stop()
{
    for (const auto& c : connections_)
        disconnect(c);
    connections_.clear();
    if (robot_ && robot_->running())
        robot_->stop(1000);
}

} // namespace parkbot::comms::station
