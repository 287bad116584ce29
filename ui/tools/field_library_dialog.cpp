#include "parkbot/ui/tools/field_library_dialog.hpp"

#include "parkbot/field/field_io.hpp"
#include "parkbot/records/field_library.hpp"
#include "parkbot/ui/models/field_files.hpp"
#include "parkbot/ui/tools/field_editor_controller.hpp"
#include "parkbot/ui/local_number.hpp"

#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace parkbot::ui::tools {

namespace {
constexpr int kFieldIdRole = Qt::UserRole + 1;
constexpr int kVersionRole = Qt::UserRole + 2;

QString areaText(double a)
{
    return QCoreApplication::translate("parkbot::ui::tools::FieldLibraryDialog", "%1 m²").arg(decimal(a, 1));
}
} // namespace

FieldLibraryDialog::FieldLibraryDialog(records::FieldLibrary* library, FieldEditorController* controller,
                                       QWidget* parent)
    : QDialog(parent)
    , library_(library)
    , controller_(controller)
{
    setWindowTitle(tr("Field Library"));
    resize(640, 480);
    auto* layout = new QVBoxLayout(this);

    // Labels with a mnemonic need their buddy, or the "&" shows (the audit saw "&Fields").
    auto* fieldsLabel = new QLabel(tr("&Fields (latest version):"), this);
    layout->addWidget(fieldsLabel);
    fields_ = new QTreeWidget(this);
    fieldsLabel->setBuddy(fields_);
    fields_->setObjectName(QStringLiteral("libraryFields"));
    fields_->setHeaderLabels({tr("Name"), tr("Version"), tr("Saved (UTC)"), tr("Area")});
    fields_->setRootIsDecorated(false);
    fields_->setToolTip(tr("Fields stored in the station's records"));
    layout->addWidget(fields_, 2);

    auto* versionsLabel = new QLabel(tr("&Versions of the selected field:"), this);
    layout->addWidget(versionsLabel);
    versions_ = new QTreeWidget(this);
    versionsLabel->setBuddy(versions_);
    versions_->setObjectName(QStringLiteral("libraryVersions"));
    versions_->setHeaderLabels({tr("Version"), tr("Saved (UTC)"), tr("Area")});
    versions_->setRootIsDecorated(false);
    versions_->setToolTip(tr("Every saved version is kept; trials refer to the version they ran on"));
    layout->addWidget(versions_, 1);

    auto* saveRow = new QHBoxLayout;
    name_ = new QLineEdit(this);
    name_->setObjectName(QStringLiteral("libraryName"));
    name_->setToolTip(tr("Name to save the current field under; an existing name gets a new version"));
    auto* nameLabel = new QLabel(tr("&Name:"), this);
    nameLabel->setBuddy(name_);
    saveRow->addWidget(nameLabel);
    saveRow->addWidget(name_, 1);
    save_ = new QPushButton(tr("&Save Current as New Version"), this);
    save_->setToolTip(tr("Store the field being edited as the next version under this name"));
    saveRow->addWidget(save_);
    layout->addLayout(saveRow);

    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("libraryStatus"));
    status_->setWordWrap(true);
    layout->addWidget(status_);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    open_ = buttons->addButton(tr("&Open Version"), QDialogButtonBox::ActionRole);
    open_->setToolTip(tr("Open the selected version in the editor"));
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);

    connect(fields_, &QTreeWidget::currentItemChanged, this, &FieldLibraryDialog::showVersions);
    connect(versions_, &QTreeWidget::itemDoubleClicked, this, &FieldLibraryDialog::openSelected);
    connect(open_, &QPushButton::clicked, this, &FieldLibraryDialog::openSelected);
    connect(save_, &QPushButton::clicked, this, &FieldLibraryDialog::saveCurrent);

    name_->setText(QString::fromStdString(controller->draft()->name()));
    refresh();
}

QString FieldLibraryDialog::statusText() const
{
    return status_->text();
}

void FieldLibraryDialog::setStatus(const QString& text, bool error)
{
    status_->setText(error ? tr("Error: %1").arg(text) : text);
    QPalette p = status_->palette();
    p.setColor(QPalette::WindowText, error ? QColor(0xb0, 0x00, 0x20) : palette().color(QPalette::WindowText));
    status_->setPalette(p);
}

void FieldLibraryDialog::refresh()
{
    const std::int64_t current = fields_->currentItem() ? fields_->currentItem()->data(0, kFieldIdRole).toLongLong() : 0;
    fields_->clear();
    try {
        for (const records::FieldVersionInfo& f : library_->list()) {
            auto* item = new QTreeWidgetItem(fields_, {QString::fromStdString(f.name), QString::number(f.version),
                                                       QString::fromStdString(f.savedUtc), areaText(f.area_m2)});
            item->setData(0, kFieldIdRole, static_cast<qlonglong>(f.fieldId));
            if (f.fieldId == current)
                fields_->setCurrentItem(item);
        }
    } catch (const std::exception& e) {
        setStatus(QString::fromUtf8(e.what()), true);
    }
    if (!fields_->currentItem() && fields_->topLevelItemCount() > 0)
        fields_->setCurrentItem(fields_->topLevelItem(0));
    for (int c = 0; c < fields_->columnCount(); ++c)
        fields_->resizeColumnToContents(c);
    showVersions();
}

void FieldLibraryDialog::showVersions()
{
    versions_->clear();
    QTreeWidgetItem* field = fields_->currentItem();
    open_->setEnabled(field != nullptr);
    if (!field)
        return;
    const std::int64_t id = field->data(0, kFieldIdRole).toLongLong();
    try {
        for (const records::FieldVersionInfo& v : library_->versions(id)) {
            auto* item = new QTreeWidgetItem(versions_, {QString::number(v.version), QString::fromStdString(v.savedUtc),
                                                         areaText(v.area_m2)});
            item->setData(0, kFieldIdRole, static_cast<qlonglong>(v.fieldId));
            item->setData(0, kVersionRole, v.version);
            versions_->setCurrentItem(item); // the newest (last) ends up selected
        }
    } catch (const std::exception& e) {
        setStatus(QString::fromUtf8(e.what()), true);
    }
    for (int c = 0; c < versions_->columnCount(); ++c)
        versions_->resizeColumnToContents(c);
}

bool FieldLibraryDialog::saveCurrent()
{
    const QString name = name_->text().trimmed();
    if (name.isEmpty()) {
        setStatus(tr("Type a name for the field."), true);
        return false;
    }
    const std::optional<Field> field = controller_->validField();
    if (!field) {
        setStatus(tr("The field has %n error(s); fix them before saving it to the library.", nullptr,
                     controller_->draft()->errorCount()),
                  true);
        return false;
    }
    try {
        // Stored under the typed name: the GeoJSON's own name follows it.
        const Field named(name.toStdString(), field->frame(), field->boundary(), field->obstacles());
        const records::FieldVersionInfo saved = library_->saveVersion(name.toStdString(), writeGeoJson({named}), named.area_m2());
        controller_->markSaved();
        setStatus(tr("Saved '%1' version %2.").arg(name).arg(saved.version), false);
        refresh();
        emit versionSaved(saved.fieldId, saved.version, saved.versionId);
        return true;
    } catch (const std::exception& e) {
        setStatus(QString::fromUtf8(e.what()), true);
        return false;
    }
}

bool FieldLibraryDialog::openSelected()
{
    QTreeWidgetItem* v = versions_->currentItem();
    if (!v) {
        setStatus(tr("Select a version to open."), true);
        return false;
    }
    const std::int64_t id = v->data(0, kFieldIdRole).toLongLong();
    const int version = v->data(0, kVersionRole).toInt();
    const QString what = tr("field library '%1' version %2")
                             .arg(fields_->currentItem() ? fields_->currentItem()->text(0) : QString())
                             .arg(version);
    try {
        const models::OpenedField opened = models::FieldFiles::fromGeoJson(library_->geojson(id, version), what);
        if (!opened.ok) {
            setStatus(opened.error, true);
            return false;
        }
        if (!controller_->loadState(opened.state, what))
            return false;
        setStatus(tr("Opened %1.").arg(what), false);
        emit versionOpened(id, version);
        return true;
    } catch (const std::exception& e) {
        setStatus(QString::fromUtf8(e.what()), true);
        return false;
    }
}

} // namespace parkbot::ui::tools
