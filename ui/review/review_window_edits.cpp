// ReviewWindow's changes to the store and its files: export, delete (after a confirmation),
// notes. The layout and the replay are in review_window.cpp.
#include "parkbot/ui/review/review_window.hpp"

#include "parkbot/records/trial_export.hpp"
#include "parkbot/ui/review/replay_controller.hpp"
#include "parkbot/ui/review/timeline_widget.hpp"
#include "parkbot/ui/review/trials_table_model.hpp"

#include <QCloseEvent>
#include <QFileDialog>
#include <QLabel>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QStatusBar>

#include <exception>

namespace parkbot::ui::review {

QString exportFormatName(ExportFormat f)
{
    switch (f) {
    case ExportFormat::Tlog: return QStringLiteral("tlog");
    case ExportFormat::Csv: return QStringLiteral("csv");
    case ExportFormat::GeoJson: return QStringLiteral("geojson");
    case ExportFormat::Mcap: return QStringLiteral("mcap");
    }
    return {};
}

void ReviewWindow::chooseExport(ExportFormat format)
{
    const auto id = currentTrialId();
    if (!id)
        return;
    const QString base = QStringLiteral("trial-%1").arg(*id);
    QString path;
    switch (format) {
    case ExportFormat::Csv:
        path = QFileDialog::getExistingDirectory(this, tr("Folder for the CSV files of trial %1").arg(*id));
        break;
    case ExportFormat::Tlog:
        path = QFileDialog::getSaveFileName(this, tr("Export trial %1 as tlog").arg(*id), base + QStringLiteral(".tlog"), tr("Telemetry logs (*.tlog)"));
        break;
    case ExportFormat::GeoJson:
        path = QFileDialog::getSaveFileName(this, tr("Export trial %1 as GeoJSON").arg(*id), base + QStringLiteral(".geojson"), tr("GeoJSON (*.geojson *.json)"));
        break;
    case ExportFormat::Mcap:
        path = QFileDialog::getSaveFileName(this, tr("Export trial %1 as MCAP").arg(*id), base + QStringLiteral(".mcap"), tr("MCAP (*.mcap)"));
        break;
    }
    if (!path.isEmpty())
        exportTrial(format, path);
}

bool ReviewWindow::exportTrial(ExportFormat format, const QString& path)
{
    const auto id = currentTrialId();
    if (!id) {
        showError(tr("Open a trial before exporting it"), false);
        return false;
    }
    try {
        const std::string p = path.toStdString();
        records::ExportCounts counts;
        switch (format) {
        case ExportFormat::Tlog: counts = records::exportTlog(store_, *id, p); break;
        case ExportFormat::Csv: counts = records::exportCsv(store_, *id, p); break;
        case ExportFormat::GeoJson: counts = records::exportGeoJson(store_, *id, p); break;
        case ExportFormat::Mcap: counts = records::exportMcap(store_, *id, p); break;
        }
        qint64 rows = 0;
        for (const auto& [name, n] : counts.rows)
            rows += n;
        statusBar()->showMessage(tr("Trial %1 exported as %2 to %3 (%n rows)", nullptr, int(rows)).arg(*id).arg(exportFormatName(format), path), 10000);
        return true;
    } catch (const std::exception& e) {
        showError(tr("Export of trial %1 failed: %2").arg(*id).arg(QString::fromUtf8(e.what())), true);
        return false;
    }
}

bool ReviewWindow::deleteTrial()
{
    const auto id = replay_->isOpen() ? std::optional<records::TrialId>(replay_->trialId()) : selectedTrialId();
    if (!id)
        return false;
    std::optional<records::TrialRow> row;
    try {
        row = store_.trial(*id);
    } catch (const std::exception& e) {
        showError(tr("Could not read trial %1: %2").arg(*id).arg(QString::fromUtf8(e.what())), true);
        return false;
    }
    if (!row) {
        refresh();
        return false;
    }
    if (row->outcome.empty()) {
        showError(tr("Trial %1 is still being recorded; it can be deleted once it has ended.").arg(*id), true);
        return false;
    }
    QMessageBox box(QMessageBox::Warning, tr("Delete trial %1?").arg(*id),
                    tr("Delete trial %1 (%2, %3, started %4 UTC) and everything recorded with it?\n\nThis cannot be undone; "
                       "export it first to keep a copy.")
                        .arg(*id)
                        .arg(QString::fromStdString(row->fieldName), TrialsTableModel::outcomeText(row->outcome),
                             QString::fromStdString(row->startedUtc)),
                    QMessageBox::Yes | QMessageBox::Cancel, this);
    box.setObjectName(QStringLiteral("confirmDeleteTrial"));
    box.button(QMessageBox::Yes)->setText(tr("Delete"));
    box.setDefaultButton(QMessageBox::Cancel);
    if (box.exec() != QMessageBox::Yes)
        return false;
    try {
        store_.deleteTrial(*id);
    } catch (const std::exception& e) {
        showError(tr("Could not delete trial %1: %2").arg(*id).arg(QString::fromUtf8(e.what())), true);
        return false;
    }
    if (replay_->isOpen() && replay_->trialId() == *id) {
        replay_->close();
        title_->setText(tr("No trial open: pick one in the table and press Enter"));
        timeline_->setEvents({});
        notes_->clear();
        emit trialClosed();
    }
    refresh();
    statusBar()->showMessage(tr("Trial %1 deleted").arg(*id), 8000);
    emit trialDeleted(*id);
    return true;
}

bool ReviewWindow::saveNotes()
{
    const auto id = currentTrialId();
    if (!id)
        return false;
    const QString text = notes_->toPlainText();
    try {
        store_.setNote(*id, text.toStdString());
    } catch (const std::exception& e) {
        showError(tr("Could not save the notes of trial %1: %2").arg(*id).arg(QString::fromUtf8(e.what())), true);
        return false;
    }
    notesBaseline_ = text;
    statusBar()->showMessage(tr("Notes of trial %1 saved").arg(*id), 5000);
    refresh(); // the table's rows carry the notes too
    emit notesSaved(*id);
    return true;
}

bool ReviewWindow::saveNotesIfChanged()
{
    if (!currentTrialId() || notes_->toPlainText() == notesBaseline_)
        return true;
    return saveNotes();
}

void ReviewWindow::closeEvent(QCloseEvent* event)
{
    saveNotesIfChanged();
    QMainWindow::closeEvent(event);
}

} // namespace parkbot::ui::review
