#pragma once

#include <QDialog>

namespace parkbot::ui {

/// Version of the station and of the autonomy core, and where the project comes from.
class AboutDialog : public QDialog {
    Q_OBJECT
public:
    explicit AboutDialog(QWidget* parent = nullptr);
};

} // namespace parkbot::ui
