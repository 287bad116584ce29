#pragma once
// The simulated robot as a child process: `parkbot-onboard --sim` sending to a station that
// listens on a loopback UDP port, so a trial on one machine still crosses the real process
// boundary and the real protocol (DESIGN.md §2). Its standard error comes back line by line;
// its end (normal, crash, failure to start) is reported once.

#include <QObject>
#include <QProcess>
#include <QString>
#include <QStringList>

#include <cstdint>

namespace parkbot::comms::station {

struct OnboardSimOptions {
    QString fieldPath;
    int trash = 10;
    int distractors = 10;
    std::uint64_t seed = 1;
    double speedUp = 0.0;       ///< simulated seconds per wall second; 0 as fast as possible
    QStringList extraArguments; ///< passed on as they are (e.g. --paper-localizer)
    QString executable;         ///< empty: findOnboardExecutable()
    bool exitWhenDone = true;   ///< --exit-when-done (a scripted trial); false keeps the robot up (the demo)
};

class OnboardProcess : public QObject {
    Q_OBJECT
public:
    explicit OnboardProcess(OnboardSimOptions options, QObject* parent = nullptr);
    ~OnboardProcess() override;

    /// $PARKBOT_ONBOARD if set, else parkbot-onboard beside this program, else on PATH; empty
    /// when none is found.
    static QString findOnboardExecutable();

    /// Starts the robot sending to 127.0.0.1:stationPort. Failures come as exited().
    void start(quint16 stationPort);
    /// Asks the robot to end (SIGTERM), kills it after grace_ms.
    void stop(int grace_ms = 3000);
    bool running() const { return process_.state() != QProcess::NotRunning; }
    QString commandLine() const { return commandLine_; }
    /// The child's process id (0 when not running), e.g. for a test that kills it.
    qint64 processId() const { return process_.processId(); }

signals:
    void stderrLine(const QString& line);
    /// The robot ended: exit code (or -1 for a crash / failure to start) and why, in words.
    void exited(int exitCode, const QString& description);

private:
    void readStderr(bool flush);

    OnboardSimOptions options_;
    QProcess process_;
    QString commandLine_;
    QByteArray partialLine_;
    bool reported_ = false;
};

} // namespace parkbot::comms::station
