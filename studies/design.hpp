// The cases of a study's designs: which value each factor takes in each case. Pure combinatorics,
// no case files (plan.hpp makes those).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "studies/study_file.hpp"

namespace tpn::studies {

// One case of a design: the factors' keys and values, in the design's factor order, each factor
// followed by the keys that go with its level (Factor::with).
using Settings = std::vector<std::pair<std::string, CaseValue>>;

// The cases of one design:
// - full factorial: every combination of the levels, the first factor varying slowest;
// - one at a time: the first level of every factor is its base; the all-base case, then each
//   factor through its other levels with the others at their base (1 + Σ (levels − 1) cases);
// - Latin hypercube (McKay, Beckman & Conover 1979): `samples` cases; each factor's range cut
//   into `samples` equal strata (equal in log10 for a log range), each stratum used once, in an
//   order and at a point within it drawn from std::mt19937_64(seed) with our own uniform and
//   shuffle (so the design is the same with every standard library). A factor given as a list
//   of values takes the level its stratum falls in; a range of integers is rounded.
std::vector<Settings> ExpandDesign(const Design& design);

// The union of the designs' cases in order, without repeats (equal keys and values).
std::vector<Settings> ExpandDesigns(const std::vector<Design>& designs);

}  // namespace tpn::studies
