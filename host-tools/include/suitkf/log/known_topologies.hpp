// The suits the host knows by the topology fingerprint their controllers send in the hello.
#pragma once

#include <cstdint>

#include "suitkf/estimator/body_model.hpp"

namespace suitkf::log {

struct KnownTopology {
  const char* name = "";
  const Segment* segments = nullptr;
  int count = 0;
  uint32_t hash = 0;
};

// nullptr when no known suit has this fingerprint.
const KnownTopology* find_topology(uint32_t hash);
// By name ("suit23", "cmu31"), for logs without a hello; nullptr if unknown.
const KnownTopology* find_topology(const char* name);

}  // namespace suitkf::log
