#pragma once
// Subcommands of `parkbot`. Each cmd_*.cpp defines its handler and registers it with a
// static CommandRegistration, so adding a subcommand touches only its own file (and the
// catalogue in main.cpp, which lists planned ones too).

#include <QStringList>

#include <functional>

namespace parkbot::cli {

/// Handler: args are the words after the subcommand name ("field check a.geojson" ->
/// {"check", "a.geojson"} for "field"). Returns the process exit code.
using CommandHandler = std::function<int(const QStringList& args)>;

struct CommandRegistration {
    CommandRegistration(const char* name, CommandHandler handler);
};

/// The handler registered for name, or an empty function.
CommandHandler findCommand(const QString& name);

} // namespace parkbot::cli
