// Shared pieces of the command-line verbs: the bundled recording, model-level and size parsing, loading a
// configuration, and writing output files. Errors are core::InputError naming the file or flag, which main
// turns into exit code 2. Thread-safety: stateless.
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "pipeline/config.h"

namespace smc::app {

// A verb: its CLI11 subcommand and what runs when it was chosen (returns the exit code).
struct Verb {
  CLI::App* command = nullptr;
  std::function<int()> run;
};

std::filesystem::path bundled_recording();

// "auto" -> 0, "1".."6" (core::kMaxModelLevel) -> level; throws core::InputError naming --model.
int parse_model_level(const std::string& text);

// The configuration of --config FILE (or defaults) with --model applied.
pipeline::Config load_config(const std::optional<std::filesystem::path>& config_file, int model_level);

// Writes text to path ("-" = standard output); throws core::InputError naming the file.
void write_text_file(const std::filesystem::path& path, const std::string& text);

// A CLI11 validator for "auto" or 1..6.
CLI::Validator model_level_validator();

// --process-size WxH (issue 7): the size the pipeline works at, the camera's images resampled to it.
void add_process_size_option(CLI::App* command, std::string& text);
// Sets config.stereo.process_width/height from "WxH" (nothing when text is empty) and validates; throws
// core::InputError naming --process-size.
void apply_process_size(const std::string& text, pipeline::Config& config);

}  // namespace smc::app
