// The command-line verbs of DESIGN section 2. Each adds its CLI11 subcommand and returns what runs it.
#pragma once

#include "app/cli_support.h"

namespace smc::app {

Verb add_process_verb(CLI::App& app);
Verb add_evaluate_verb(CLI::App& app);
Verb add_synth_verb(CLI::App& app);
Verb add_disparity_verb(CLI::App& app);
Verb add_bench_verb(CLI::App& app);
Verb add_serve_verb(CLI::App& app);
Verb add_calibrate_verb(CLI::App& app);
Verb add_record_verb(CLI::App& app);
Verb add_devices_verb(CLI::App& app);

}  // namespace smc::app
