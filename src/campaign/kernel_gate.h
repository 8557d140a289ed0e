// One kernel through a campaign on some generators, summed and held to the gate rule:
// what the library's run_gate and the verifier's user-kernel claim both need.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "campaign/campaign.h"

namespace wtcheck {

struct KernelGateRun {
  CampaignResult campaign;
  Counts total;          // over every generator
  GatedFailures gated;   // the gate rule (judge/gate_rule.h) on `total`, every failure counted
  // The saved case of the gated failure (false negative or crack) that comes first in
  // generator order and case index; nullptr when the kernel passed.
  const FailureRecord* first_gated_failure() const;
};

// Runs `kernel` on `cases` cases of each of `generators` and saves failures under `out`.
KernelGateRun gate_kernel(const KernelInfo& kernel, const std::vector<const GeneratorInfo*>& generators,
                          std::uint64_t cases, std::uint64_t seed, unsigned threads, const std::filesystem::path& out);

// A kernel's name as a folder name: ':' (plugin:NAME, cmd:NAME) becomes '_'.
std::string kernel_folder_name(std::string_view kernel);

}  // namespace wtcheck
