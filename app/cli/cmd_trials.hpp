#pragma once
// parkbot trials list|show|export|import|delete|note (DESIGN.md §8, docs/records.md): the
// recorded trials of a records database. Shared pieces of cmd_trials*.cpp.

#include "parkbot/records/sqlite_trial_store.hpp"

#include <QCommandLineOption>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <memory>

namespace parkbot::cli::trials {

/// The station's default records database (the user's data folder).
QString defaultDatabasePath();
/// The --db option, defaulting to defaultDatabasePath().
QCommandLineOption databaseOption();
/// Opens an existing database (creating it only when create); a writing store, so trials that
/// ended abruptly are found and marked interrupted. Throws parkbot::Error naming the file.
std::unique_ptr<records::SqliteTrialStore> openStore(const QString& path, bool create = false);
/// A trial id from the command line, or 0 with a message in *error.
records::TrialId parseTrialId(const QString& text, QString* error);

int exportTrial(const QStringList& args);
int importTrial(const QStringList& args);

} // namespace parkbot::cli::trials
