#pragma once

#include <QMainWindow>

class QLabel;

namespace parkbot::ui {

/// The station's main window. For now: menus, an empty map area and a status bar;
/// the map, fleet and trial views grow into it.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);

public slots:
    void showAbout();

private:
    QLabel* placeholder_ = nullptr;
};

} // namespace parkbot::ui
