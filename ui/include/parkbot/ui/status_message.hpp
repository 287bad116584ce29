#pragma once
// A message in a QStatusBar's own area, left of its permanent figures, that fits whatever room
// they leave: elided with "…" when it is longer, shown whole again when the room comes back,
// and not shown under a minimum (the station's messages are all in Messages too). QStatusBar
// clips its message at the first permanent widget, mid-word ("Link lost: no frame from the ro"),
// and the room changes as the cursor's coordinates appear and go.

#include <QElapsedTimer>
#include <QObject>
#include <QString>

class QStatusBar;

namespace parkbot::ui {

class StatusMessage : public QObject {
    Q_OBJECT
public:
    static constexpr int kMinimumRoom_px = 120;

    /// Watches bar and its permanent widgets (those present now and added later).
    explicit StatusMessage(QStatusBar* bar);

    /// Shows text for timeout_ms (0: until the next one).
    void show(const QString& text, int timeout_ms);
    /// The message as given (the bar shows it whole, elided or not at all).
    const QString& text() const { return text_; }
    /// The pixels left of the first permanent widget shown (the whole bar before it is laid out).
    int room() const;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void fit();
    void fitSoon();

    QStatusBar* bar_;
    QString text_;
    int timeout_ms_ = 0;
    QElapsedTimer since_;
    bool fitting_ = false;  ///< our own showMessage/clearMessage: not someone else's change
    bool fitDue_ = false;
};

} // namespace parkbot::ui
