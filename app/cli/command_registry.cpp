#include "command_registry.hpp"

#include <QHash>

namespace parkbot::cli {
namespace {

QHash<QString, CommandHandler>& registry()
{
    static QHash<QString, CommandHandler> commands;
    return commands;
}

} // namespace

CommandRegistration::CommandRegistration(const char* name, CommandHandler handler)
{
    registry().insert(QString::fromLatin1(name), std::move(handler));
}

CommandHandler findCommand(const QString& name) { return registry().value(name); }

} // namespace parkbot::cli
