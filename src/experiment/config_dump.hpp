// A Config as canonical YAML: every key, in schema order, numbers as the
// shortest decimal that reads back exactly. Reading the dump gives the same
// Config, so it is what a run folder's config.yaml holds and what the
// config hash is taken of.
#pragma once

#include <cstdint>
#include <string>

#include "experiment/config.hpp"

namespace limbmpc::experiment {

std::string dump_config(const Config& config);

// FNV-1a 64-bit of the text, as 16 hex digits.
std::string hash_text(const std::string& text);

}  // namespace limbmpc::experiment
