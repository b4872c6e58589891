// SPDX-License-Identifier: BSD-3-Clause
// The command line of bezmesh: the table of options (every one takes a value and has a
// default), --help, the parsing of argv, the conversion of values, and the settings file
// (settings.txt) of a run folder, which --restart reads back. Bad values throw Failure.
#ifndef bezmesh_cli_Options_h
#define bezmesh_cli_Options_h

#include "Geometry/Point.h"

#include <map>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace bezmesh_cli
{

struct OptionSpec
{
  const char* name;
  const char* value; // placeholder in --help
  const char* defaultValue;
  const char* help;
};

// Every option, in the order of --help.
const std::vector<OptionSpec>& optionSpecs();

// Option name -> value, as given (values stay strings until the settings are built, so
// that settings.txt reproduces them exactly).
using Values = std::map<std::string, std::string>;

void printHelp(std::ostream& os);

// Options of argv, in order (getopt_long: --name value or --name=value); help is set by
// --help.
std::vector<std::pair<std::string, std::string>> parseCommandLine(
  int argc, char* argv[], bool& help);

// Every option with its default.
Values defaults();

// Value conversion: the whole string must be the value (status 2 otherwise).
double number(const Values& values, const std::string& name);
long integer(const Values& values, const std::string& name);
bezmesh::Point2 pair(const Values& values, const std::string& name);
bool flag(const Values& values, const std::string& name);

// The shortest text that reads back to the same double, for messages.
std::string readable(double value);

// The settings file of a run folder: every setting but --restart and --output, one
// "name=value" line each.
extern const char* const SettingsFile;
void writeSettings(const std::string& directory, const Values& values);
// Overrides `values` with the file's; a line that is not a known setting is a failure.
void readSettings(const std::string& path, Values& values);

} // namespace bezmesh_cli

#endif
