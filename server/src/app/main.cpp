// stereomocap: markerless motion capture from a stereo camera (DESIGN section 2 lists the verbs).
// Exit codes: 0 success, 1 internal failure, 2 bad arguments or bad input (the message names it).
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <iostream>
#include <vector>

#include "app/verbs.h"
#include "core/check.h"

int main(int argc, char** argv) {
  CLI::App app{"stereomocap " SMC_VERSION ": markerless motion capture from a stereo camera"};
  app.require_subcommand(1);
  app.set_version_flag("--version", SMC_VERSION);
  const std::vector<smc::app::Verb> verbs = {
      smc::app::add_process_verb(app),   smc::app::add_evaluate_verb(app), smc::app::add_synth_verb(app),
      smc::app::add_disparity_verb(app), smc::app::add_bench_verb(app),    smc::app::add_serve_verb(app),
      smc::app::add_calibrate_verb(app), smc::app::add_record_verb(app),   smc::app::add_devices_verb(app),
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message naming the flag or value
    return 2;
  }
  try {
    for (const smc::app::Verb& verb : verbs) {
      if (verb.command->parsed()) return verb.run();
    }
  } catch (const smc::core::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
