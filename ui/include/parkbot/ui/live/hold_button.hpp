#pragma once
// A button for commands that move the robot: it acts only when held for holdTime_ms (1 s by
// default) with the progress drawn across it, so a stray click or a bump never starts a robot.
// Releasing early, or losing focus, cancels. Mouse and keyboard (Space while focused) both work.

#include <QElapsedTimer>
#include <QPushButton>
#include <QTimer>

namespace parkbot::ui::live {

class HoldButton : public QPushButton {
    Q_OBJECT
public:
    explicit HoldButton(const QString& text, QWidget* parent = nullptr);
    void setHoldTime(int ms) { hold_ms_ = ms; }
    int holdTime() const { return hold_ms_; }
    /// 0..1 while held, 0 otherwise.
    double holdProgress() const { return progress_; }

signals:
    /// Held long enough: the command may go.
    void confirmed();
    /// Released (or focus lost) before the hold time.
    void cancelled();

protected:
    void paintEvent(QPaintEvent* e) override;
    void focusOutEvent(QFocusEvent* e) override;

private:
    void begin();
    void end();
    void tick();
    int hold_ms_ = 1000;
    double progress_ = 0;
    bool holding_ = false, fired_ = false;
    QElapsedTimer since_;
    QTimer timer_;
};

} // namespace parkbot::ui::live
