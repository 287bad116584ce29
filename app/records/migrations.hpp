#pragma once
// Forward-only schema migrations: step i takes user_version i to i + 1, in one
// transaction, so a crash mid-migration leaves the previous version intact.

#include <string>
#include <vector>

namespace parkbot::records {

class Database;

const std::vector<std::string>& migrationSteps();
void migrate(Database& db, int fromVersion);

} // namespace parkbot::records
