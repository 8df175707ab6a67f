#pragma once
// The plant-parameter distribution of an identified.json (`--perturb-from`,
// src/batch/identified_distribution.h, docs/robustness.md "Plants from an identification").
//
// Read from an identified.json ("schema": "adrc.identification/1"; every other key is ignored):
//   $.parameters.<name>.estimate        the estimate (not identifiable: the value it was held at)
//   $.parameters.<name>.identifiable    true: in the multivariate normal; false: the fallback
//   $.covariance.parameters             the identified names, the covariance's order
//   $.covariance.matrix                 k × k, parameter units
//   $.identifiability.combinations[i].terms   {name: coefficient}: one identified name (the base
//                                       parameter that stands for the combination), the others
//                                       not identifiable
// The same keys, plus "source", "source_fnv1a64" and "fallback_percent", are what
// IdentifiedDistributionToJson writes (into a tune's job.json and a robustness study's files), so
// a job needs no other file to resume. Every problem is an InputError naming the file, the JSON
// path, the value and what is allowed.

#include <nlohmann/json.hpp>
#include <string>

#include "src/batch/identified_distribution.h"
#include "src/io/json/json_reader.h"

namespace adrc {

/// Reads and validates the distribution at `node` (an identified.json's root, or the object
/// IdentifiedDistributionToJson wrote). `text_hash`: FNV-1a-64 of the file's text when read from
/// the file (then "source" is the node's source); empty: taken from the object.
IdentifiedPlantDistribution IdentifiedDistributionFromJson(const JsonNode& node,
                                                           const std::string& text_hash = {});

/// Reads `path` (an identified.json). Throws InputError "<path>: …".
IdentifiedPlantDistribution LoadIdentifiedDistribution(const std::string& path);

/// The distribution as an object IdentifiedDistributionFromJson reads back (to the same bits).
nlohmann::json IdentifiedDistributionToJson(const IdentifiedPlantDistribution& d);

/// One line for reports: "<file> (FNV-1a <hash>): 5 identified parameters (multivariate normal),
/// 2 not identifiable (uniform ±20 % around the file's value: J1, viscous_2)".
std::string IdentifiedDistributionText(const IdentifiedPlantDistribution& d);

}  // namespace adrc
