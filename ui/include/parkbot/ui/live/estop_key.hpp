#pragma once
// F1 as the e-stop from every window of the application, modal dialogs included. A QShortcut
// with Qt::ApplicationShortcut does not fire while a modal dialog (Open field, a question box)
// blocks the main window: the audit pressed F1 over the Open dialog with the robot running and
// nothing happened. This filter sits on the application and sees the key before any window.

#include <QObject>

namespace parkbot::ui::live {

class EStopKey : public QObject {
    Q_OBJECT
public:
    /// Installs itself on the application (QCoreApplication::instance()) until destroyed.
    explicit EStopKey(QObject* parent = nullptr);
    ~EStopKey() override;

signals:
    /// F1 went down (not an auto-repeat) in any window of the application.
    void pressed();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
};

} // namespace parkbot::ui::live
