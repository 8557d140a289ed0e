// Reads a claims ledger ("wtcheck-claims/1") back into a Ledger, for the report writers.
// Strict: a missing or mistyped field is an InputError naming the file and field.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "reports/claims_report.h"

namespace wtcheck {

Ledger ledger_from_json(const nlohmann::json& j, const std::string& file);

}  // namespace wtcheck
