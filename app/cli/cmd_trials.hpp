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
enum class StoreAccess {
    Read,   ///< list, show, export: an existing current database, never created, migrated or converted
    Write,  ///< delete, note: an existing database
    Create, ///< import: created when missing
};
/// Opens the records database. A reading open still marks the trials whose recorder has died
/// as interrupted (reopening for writing just for that) where the file is a writable WAL
/// database; otherwise it writes nothing. Throws parkbot::Error naming the file.
std::unique_ptr<records::SqliteTrialStore> openStore(const QString& path, StoreAccess access);
/// A trial id from the command line, or 0 with a message in *error.
records::TrialId parseTrialId(const QString& text, QString* error);

int exportTrial(const QStringList& args);
int importTrial(const QStringList& args);

} // namespace parkbot::cli::trials
