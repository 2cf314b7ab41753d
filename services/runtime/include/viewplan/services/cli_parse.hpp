// The command line of every viewplan executable: parsed as CLI11_PARSE does, except that
// a usage error (an unknown option, a value out of range, a missing one) exits with 2,
// the project's code for bad input, as a bad scenario file does. CLI11's own codes (105
// for a failed check, 106 for an extra argument, ...) are not promised to anyone.
//
//   int main(int argc, char** argv) {
//     CLI::App app{"..."};
//     VIEWPLAN_CLI_PARSE(app, argc, argv);
//     ...
//   }
#pragma once
#include <CLI/CLI.hpp>

#include "viewplan/services/setting_options.hpp"

namespace viewplan::services {

/// What a parse error exits with: 0 for --help (CLI11 prints it), 2 for every usage
/// error (CLI11 prints the message).
inline int ExitCodeFor(const CLI::App& app, const CLI::ParseError& error) {
  return app.exit(error) == 0 ? 0 : 2;
}

/// A check for an unsigned option (a seed): CLI11 would take "-3" and wrap it into
/// 18446744073709551613. Checked on the text, before the conversion.
inline CLI::Validator NotNegative() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const auto first = text.find_first_not_of(" \t");
        return first != std::string::npos && text[first] == '-' ? "must be 0 or more, got " + text
                                                                : "";
      },
      "NUMBER >= 0");
}

}  // namespace viewplan::services

/// CLI11_PARSE with usage errors exiting 2 (see above), and errors about a setting read
/// from the environment naming the variable (SourceOf); returns from the calling main().
#define VIEWPLAN_CLI_PARSE(app, argc, argv)                         \
  do {                                                              \
    try {                                                           \
      ::viewplan::services::RememberCommandLine((argc), (argv));    \
      (app).parse((argc), (argv));                                  \
    } catch (const CLI::ParseError& parse_error) {                  \
      return ::viewplan::services::ExitCodeFor((app), parse_error); \
    }                                                               \
  } while (false)
