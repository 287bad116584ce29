#pragma once
// Shared pieces of the command line: the JSON / error conventions of DESIGN.md §8.
//  - with --json a command prints exactly one JSON object (one line) on stdout;
//  - progress goes to stderr;
//  - bad input: exit code kExitBadInput and one line "parkbot CMD: what is wrong (where)".

#include <QCommandLineParser>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <initializer_list>
#include <optional>

namespace parkbot {
struct GeoPoint;
}

namespace parkbot::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1; ///< the input (file, field, option value) is wrong
inline constexpr int kExitUsage = 2;    ///< the command line itself is wrong

/// Prints the object as one compact line on stdout.
void printJson(const QJsonObject& object);
/// Prints "parkbot <command>: <message>" on stderr and returns code.
int fail(const QString& command, const QString& message, int code = kExitBadInput);
/// Prints a line to stderr (progress, warnings).
void progress(const QString& line);

/// Parses args into parser with "parkbot <command>" as the program name. Handles
/// --help (prints, returns kExitOk in *exitCode) and usage errors (kExitUsage).
/// Returns false when the caller must return *exitCode now.
bool parseArgs(QCommandLineParser& parser, const QString& command, const QStringList& args, int* exitCode);

/// One subcommand of a command group ("parkbot field check ..."): its name, usage line and body.
struct Subcommand {
    const char* name;
    const char* usage; ///< e.g. "parkbot field check FIELD [--json]"
    int (*run)(const QStringList& args);
};
/// Runs the subcommand args[0] names with the rest of args; prints the usage lines for no
/// subcommand (kExitUsage) or --help (kExitOk), and fails for an unknown one.
int dispatchSubcommand(const QString& group, const QStringList& args, std::initializer_list<Subcommand> subcommands);

/// QString::toDouble, except that "nan" and "inf" (which it reads as numbers) set *ok false: an
/// option range check such as v <= 0 would let NaN through.
double toFiniteDouble(const QString& text, bool* ok);

/// The first of outputs (option name, path; unset ones empty) that names the same file as the
/// input or as an earlier output: a message for fail(), empty when they are all distinct. An
/// output written over its own input would destroy what is being read.
QString clashingOutput(const QString& input, std::initializer_list<std::pair<QString, QString>> outputs);

/// "LAT,LON" in degrees -> GeoPoint; nullopt (with message) when malformed or out of range.
std::optional<GeoPoint> parseLatLon(const QString& text, QString* error);

} // namespace parkbot::cli
