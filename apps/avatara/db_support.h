// What the `avatara db` subcommands share: the database file first, --json, and how units are
// printed for people and programs.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <QJsonObject>
#include <QString>

#include "apps/avatara/command_line.h"
#include "motiondb/database.h"

namespace avatara::cli::db {

using motiondb::Database;

void print(const QJsonObject& o);
inline QString q(const std::string& s) { return QString::fromStdString(s); }
bool parseId(const std::string& text, long long& out);

struct Command {
  std::string name;
  Flags flags;
  std::string db;
};

// Parses the command line; with --help prints usage and returns exit 0; on a bad line returns
// the usage exit; otherwise fills `out` and returns nothing.
std::optional<int> parse(const std::string& name, const std::vector<std::string>& args, std::vector<FlagSpec> specs,
                         const std::string& synopsis, const std::string& summary, Command& out);
// --min and --max of import and segment: the shortest and longest automatic unit.
std::optional<int> readSegmentation(const Command& c, motiondb::SegmentationOptions& options);
QJsonObject unitJson(const motiondb::UnitRow& u, float fps);
void printUnits(const std::vector<motiondb::UnitRow>& units, float fps);

int runInit(const std::vector<std::string>& args);
int runImport(const std::vector<std::string>& args);
int runSegment(const std::vector<std::string>& args);
int runAnnotate(const std::vector<std::string>& args);
int runList(const std::vector<std::string>& args);
int runQuery(const std::vector<std::string>& args);
int runBuildGraph(const std::vector<std::string>& args);
int runSplice(const std::vector<std::string>& args);
int runCheck(const std::vector<std::string>& args);
int runExportEaf(const std::vector<std::string>& args);
int runImportEaf(const std::vector<std::string>& args);

}  // namespace avatara::cli::db
