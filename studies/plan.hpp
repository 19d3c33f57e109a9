// A study's plan: its cases as case files, each with the hash of its inputs. Made and checked
// (every case file loaded as `tpn check` would) before anything is written or run.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "studies/design.hpp"
#include "studies/study_file.hpp"

namespace tpn::studies {

struct PlannedCase {
  std::string id;     // "c001": the folder under cases/
  Settings factors;   // every factor of the designs that made it
  std::string label;  // "speed_kmh = 30, load_N = 1000"
  // The case file: the base case with [set] and the factors written in, paths made absolute.
  std::string case_toml;
  // FNV-1a (64 bit) of what decides the case's result: tpn's version, the analysis, the preset
  // and the case resolved with its tire file (`tpn check`'s printout without its comment lines).
  // A case whose folder holds a result with this hash is not run again.
  std::string input_hash;
};

struct StudyPlan {
  StudySpec spec;
  std::vector<std::string> factor_keys;  // every factor key, in order of first appearance
  std::vector<PlannedCase> cases;
};

// The study's cases. Cases that resolve to the same inputs (e.g. the same point reached by two
// designs) are one case with the factors of both. Throws core::InputError naming the study
// file, the case and the key when a case is not a valid case file.
StudyPlan MakePlan(const StudySpec& spec, std::string_view tpn_version);

// FNV-1a, 64 bit, as 16 hex digits: stable across platforms and standard libraries.
std::string Fnv1aHex(std::string_view text);

}  // namespace tpn::studies
