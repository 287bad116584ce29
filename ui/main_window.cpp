#include "parkbot/ui/main_window.hpp"

#include "parkbot/ui/about_dialog.hpp"

#include <QApplication>
#include <QLabel>
#include <QMenuBar>
#include <QStatusBar>

namespace parkbot::ui {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent)
{
    setWindowTitle(tr("Parkbot Station"));
    setObjectName(QStringLiteral("parkbotMainWindow"));
    resize(1200, 800);

    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* quit = file->addAction(tr("&Quit"), qApp, &QApplication::closeAllWindows);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* about = help->addAction(tr("&About Parkbot"), this, &MainWindow::showAbout);
    about->setObjectName(QStringLiteral("actionAbout"));

    placeholder_ = new QLabel(tr("No field loaded. Field planning and live supervision are not built yet."), this);
    placeholder_->setAlignment(Qt::AlignCenter);
    setCentralWidget(placeholder_);
    statusBar()->showMessage(tr("No robot connected"));
}

void MainWindow::showAbout()
{
    AboutDialog dialog(this);
    dialog.exec();
}

} // namespace parkbot::ui
