// A Config as canonical YAML: every key, in schema order, numbers as the
// shortest decimal that reads back exactly. Reading the dump gives the same
// Config, so it is what a run folder's config.yaml and trial.yaml hold.
#pragma once

#include <cstdint>
#include <string>

#include "experiment/config/config.hpp"

namespace limbmpc::experiment {

// Every key of the config, defaults included: a trial's identity.
std::string dump_config(const Config& config);
// The same as the base of a resolved sweep config: leg.links only where the
// config gave them, since the sweep's options may change the person they are
// derived from (human.*).
std::string dump_base_config(const Config& config);

// FNV-1a 64-bit of the text, as 16 hex digits.
std::string hash_text(const std::string& text);

// FNV-1a 64-bit of a file's bytes; throws std::runtime_error if unreadable.
std::string file_digest(const std::string& path);

// What a trial's config hash is taken of: the dump with the scene named by
// its contents (scene_source's digest: the file's bytes, or the MJCF text
// generated for the human), not by its path, so that a run resumes from
// another checkout or machine, and a changed scene file or body reruns its
// trials. (Files the MJCF includes are not part of the digest.)
std::string config_identity(const Config& config);

}  // namespace limbmpc::experiment
