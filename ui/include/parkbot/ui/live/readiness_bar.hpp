#pragma once
// The line that is always visible: whether the robot may start, and why not. Large bold text on
// an opaque background; the state is in words and a symbol, the colour only repeats it.

#include <QFrame>
#include <QStringList>

class QLabel;

namespace parkbot::ui::live {

class ReadinessBar : public QFrame {
    Q_OBJECT
public:
    explicit ReadinessBar(QWidget* parent = nullptr);
    QString stateText() const;
    QString reasonsText() const;

public slots:
    /// state: comms::station::ReadinessState as int (Readiness::changed).
    void setReadiness(int state, const QString& text, const QStringList& reasons);

    /// Manual drive on: the line says so beside the state (the arrow keys drove a "PAUSED" robot
    /// with nothing on screen saying they would).
    void setManualDrive(bool on);

private:
    void render();
    QLabel* state_;
    QLabel* reasons_;
    int stateValue_ = 0;
    QString text_;
    QStringList reasonList_;
    bool manualDrive_ = false;
};

} // namespace parkbot::ui::live
