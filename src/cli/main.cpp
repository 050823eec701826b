// colibri — command-line front end: trim, simulate, linearize and describe an
// aircraft from its description file. Readable summaries go to stdout, result
// files to the --out folder, errors to stderr with a non-zero exit status:
// 2 for a bad command line (CLI11's checks, and names or units the aircraft
// refuses), 1 for every other error.
//
//   options.cpp        the commands and options (CLI11): parser, --help, errors
//   values.cpp         values with units, names checked against the aircraft,
//                      the environment settings
//   commands.cpp       what each command does
//   progress_line.cpp  --progress on stderr
//   initial.cpp        reading a trim.json for simulate --initial

#include <cstdio>

#include "commands.hpp"
#include "options.hpp"
#include "values.hpp"

int main(int argc, char** argv) {
  colibri_cli::Args a;
  CLI::App app{"colibri: flight dynamics of multirotor aircraft from their description files",
               "colibri"};
  colibri_cli::DefineCommands(app, a);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version: printed to stdout, status 0
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s\n", colibri_cli::ParseErrorMessage(app, e).c_str());
    return 2;
  }
  const std::vector<CLI::App*> given = app.get_subcommands();
  if (given.empty()) {
    std::fprintf(stderr, "colibri: no command given\n\n%s", app.help().c_str());
    return 2;
  }
  a.command = given.front()->get_name();
  if (a.command == "help") {
    const std::string text =
        a.help_topic.empty()
            ? app.get_formatter()->make_help(&app, "colibri", CLI::AppFormatMode::Normal)
            : app.get_subcommand(a.help_topic)->help("colibri");
    std::printf("%s", text.c_str());
    return 0;
  }
  try {
    return colibri_cli::Run(a);
  } catch (const colibri_cli::UsageError& e) {
    std::fprintf(stderr, "colibri %s: %s (see 'colibri %s --help')\n", a.command.c_str(), e.what(),
                 a.command.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "colibri: error: %s\n", e.what());
    return 1;
  }
}
