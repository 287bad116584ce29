#include "parkbot/ui/about_dialog.hpp"

#include "parkbot/core/version.hpp"

#include <QDialogButtonBox>
#include <QLabel>
#include <QVBoxLayout>

namespace parkbot::ui {

AboutDialog::AboutDialog(QWidget* parent)
    : QDialog(parent)
{
    setWindowTitle(tr("About Parkbot"));
    setObjectName(QStringLiteral("aboutDialog"));
    auto* layout = new QVBoxLayout(this);
    auto* text = new QLabel(this);
    text->setObjectName(QStringLiteral("aboutText"));
    text->setTextFormat(Qt::RichText);
    text->setText(tr("<h3>Parkbot Station %1</h3>"
                     "<p>Ground station for an autonomous litter-picking robot for park lawns.</p>"
                     "<p>Autonomy core %2, Qt %3.</p>")
                      .arg(QStringLiteral(PARKBOT_VERSION_STRING), QString::fromLatin1(parkbot::coreVersion()),
                           QString::fromLatin1(qVersion())));
    layout->addWidget(text);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
}

} // namespace parkbot::ui
