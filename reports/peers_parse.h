// Reads a peer table ("wtcheck-peers/1") back into PeersResult, for the report writers.
// Strict: a missing or mistyped field is an InputError naming the file and field.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "reports/peers_report.h"

namespace wtcheck {

PeersResult peers_from_json(const nlohmann::json& j, const std::string& file);

}  // namespace wtcheck
