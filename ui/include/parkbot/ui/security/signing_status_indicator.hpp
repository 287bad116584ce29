#pragma once
// A compact link-security indicator for the status panel: a padlock shape (closed: signed,
// open: not signed) and the same in words, plus the rejected-frame count by reason. Nothing is
// told by colour alone. Fed by showState() with plain values, or by watch() polling a link once a
// second (reads only; the link stays the comms layer's).

#include "parkbot/comms/link/link_statistics.hpp"

#include <QPointer>
#include <QWidget>

class QLabel;
class QTimer;

namespace parkbot::comms::link {
class MavlinkLink;
}

namespace parkbot::ui::security {

class SigningStatusIndicator : public QWidget {
    Q_OBJECT
public:
    explicit SigningStatusIndicator(QWidget* parent = nullptr);

    /// Polls link (isSigned, requiresSigned, statistics) every second; nullptr stops.
    void watch(comms::link::MavlinkLink* link);
    QString text() const;

public slots:
    void showState(bool isSigned, bool requiresSigned, const parkbot::comms::link::LinkStats& stats);

private:
    QLabel* lock_ = nullptr;
    QLabel* state_ = nullptr;
    QLabel* rejected_ = nullptr;
    QTimer* poll_ = nullptr;
    QPointer<comms::link::MavlinkLink> link_;
};

/// The padlock pixmap (closed or open), px high, black outline on its fill.
QPixmap padlockPixmap(bool closed, int px);

} // namespace parkbot::ui::security
