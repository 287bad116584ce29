#pragma once
// The operator's commands with their outcomes. Commands that move the robot (arm, start, resume,
// rake cycle, brush, clear e-stop) are HoldButtons: press and hold 1 s. E-STOP never asks: it is
// enabled, acts on press, is visible unless the window carries its own (setEStopInWindow), and
// F1 triggers it from anywhere in the application
// (Qt::ApplicationShortcut; F1 because no text field or button takes it, unlike Space). A latched
// e-stop is shown in words until it is cleared. Each command's outcome (in the answers line and
// the button's tooltip) says pending (with retries), acknowledged (with latency) or failed (with
// the reason).

#include <QFrame>
#include <QMap>
#include <QStringList>

class QGridLayout;
class QLabel;
class QPushButton;
class QShortcut;

namespace parkbot::comms::station {
class RunController;
}

namespace parkbot::ui::live {

class HoldButton;

class CommandPanel : public QFrame {
    Q_OBJECT
public:
    explicit CommandPanel(QWidget* parent = nullptr);
    /// Connects the buttons to run's slots and run's outcomes to this panel.
    void attach(comms::station::RunController* run);

    QPushButton* estopButton() const { return estop_; }
    /// The button of a command key ("upload", "arm", "start", "pause", "resume", "abort",
    /// "reset-estop", "rake", "brush"); nullptr for an unknown key.
    QPushButton* button(const QString& key) const { return buttons_.value(key); }
    /// The last outcome of a command key (also "estop"); "\u2014" before the first. It is in the
    /// button's tooltip, and the last two commands' outcomes are in the answers line.
    QString outcomeText(const QString& key) const;
    /// The answers line: the last two commands' outcomes, newest first, "Name: outcome" each.
    QString answersText() const;
    bool estopLatchedShown() const;
    QShortcut* estopShortcut() const { return shortcut_; }
    /// A window with its own always-visible e-stop makes this one a second: it is hidden then,
    /// so every run command fits a 768 px screen's dock (the shortcut stays the window's).
    void setEStopInWindow(bool inWindow);

public slots:
    /// RunController::commandChanged
    void showCommand(const QString& key, int state, int attempts, double latency_ms, const QString& detail);
    /// HEARTBEAT custom_mode (mission::MissionState as int; -1 unknown): shows a latched e-stop.
    void setMissionState(int state);

signals:
    void uploadRequested();
    void armRequested();
    void startRequested();
    void pauseRequested();
    void resumeRequested();
    void abortRequested();
    void estopRequested();
    void resetEStopRequested();
    void rakeRequested();
    void brushRequested(bool on);

protected:
    void resizeEvent(QResizeEvent* e) override;

private:
    /// Lays the buttons out in as many columns (1-3) as the widest one's words fit.
    void reflow();
    QPushButton* addCommand(const QString& key, QPushButton* b, const QString& name, const QString& tip);
    QGridLayout* grid_ = nullptr;
    QPushButton* estop_ = nullptr;
    QLabel* latched_ = nullptr;
    QShortcut* shortcut_ = nullptr;
    QMap<QString, QPushButton*> buttons_;
    QMap<QString, QString> outcomes_; ///< key -> its last outcome
    QMap<QString, QString> names_;    ///< key -> its name in the answers line
    QMap<QString, QString> tips_;     ///< key -> what it does (its tooltip before an outcome)
    QStringList answerOrder_;         ///< keys of the last two outcomes, newest first
    QStringList order_;               ///< the buttons' keys in reading order
    int columns_ = 0;                 ///< reflow()'s columns now
    QLabel* answers_ = nullptr;
    bool brushOn_ = false;
};

} // namespace parkbot::ui::live
