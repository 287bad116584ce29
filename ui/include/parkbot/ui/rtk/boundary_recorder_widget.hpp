#pragma once
// Recording a boundary by driving: Start / Pause (Resume) / Undo / Close ring for a
// comms::station::BoundaryRecorder, with the point count and length in large type and the
// recorder's status line (why it is paused). The ring itself comes out of the recorder's
// ringClosed signal.

#include <QWidget>

class QLabel;
class QPushButton;

namespace parkbot::comms::station {
class BoundaryRecorder;
}

namespace parkbot::ui::rtk {

class BoundaryRecorderWidget : public QWidget {
    Q_OBJECT
public:
    /// undoPoints: points removed by one Undo (5 = 1 m at 0.2 m spacing).
    explicit BoundaryRecorderWidget(comms::station::BoundaryRecorder& recorder, int undoPoints = 5, QWidget* parent = nullptr);

    QString statusText() const;
    QString tallyText() const;
    QString errorText() const;

private:
    void refresh();

    comms::station::BoundaryRecorder& recorder_;
    int undoPoints_;
    QPushButton* start_ = nullptr;
    QPushButton* pause_ = nullptr;
    QPushButton* undo_ = nullptr;
    QPushButton* close_ = nullptr;
    QLabel* tally_ = nullptr;
    QLabel* status_ = nullptr;
    QLabel* error_ = nullptr;
};

} // namespace parkbot::ui::rtk
