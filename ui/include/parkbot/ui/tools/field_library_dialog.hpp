#pragma once
// The field library: fields saved in the station's records with every version kept, so a
// trial can name the exact field it ran on. Lists the fields (latest version, date, area)
// and the versions of the one selected; opens a version into the editor; saves the
// current field as the next version. The main window passes the FieldLibrary (the app
// opens the database; ui never does).

#include <QDialog>

#include <cstdint>

class QLabel;
class QLineEdit;
class QPushButton;
class QTreeWidget;

namespace parkbot::records {
class FieldLibrary;
}

namespace parkbot::ui::tools {

class FieldEditorController;

class FieldLibraryDialog : public QDialog {
    Q_OBJECT
public:
    FieldLibraryDialog(records::FieldLibrary* library, FieldEditorController* controller, QWidget* parent = nullptr);

    QTreeWidget* fieldList() const { return fields_; }
    QTreeWidget* versionList() const { return versions_; }
    QLineEdit* nameEdit() const { return name_; }
    /// The last outcome or error shown in the dialog.
    QString statusText() const;

public slots:
    void refresh();
    /// Saves the editor's valid field as the next version under the name typed.
    bool saveCurrent();
    /// Opens the selected version into the editor.
    bool openSelected();

signals:
    /// A version was saved or opened (versionId: field_versions.id, for trial records).
    void versionSaved(std::int64_t fieldId, int version, std::int64_t versionId);
    void versionOpened(std::int64_t fieldId, int version);

private:
    void showVersions();
    void setStatus(const QString& text, bool error);

    records::FieldLibrary* library_;
    FieldEditorController* controller_;
    QTreeWidget* fields_ = nullptr;
    QTreeWidget* versions_ = nullptr;
    QLineEdit* name_ = nullptr;
    QPushButton* open_ = nullptr;
    QPushButton* save_ = nullptr;
    QLabel* status_ = nullptr;
};

} // namespace parkbot::ui::tools
