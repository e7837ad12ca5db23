#include "suitkf/log/known_topologies.hpp"

#include <cstring>

#include "suitkf/estimator/topologies/cmu31.hpp"
#include "suitkf/estimator/topologies/suit23.hpp"
#include "suitkf/estimator/topology_hash.hpp"

namespace suitkf::log {
namespace {

const KnownTopology kKnown[] = {
    {"suit23", topologies::kSuit23, topologies::kSuit23Count,
     topology_hash(topologies::kSuit23, topologies::kSuit23Count)},
    {"cmu31", topologies::kCmu31, topologies::kCmu31Count,
     topology_hash(topologies::kCmu31, topologies::kCmu31Count)},
};

}  // namespace

const KnownTopology* find_topology(uint32_t hash) {
  for (const KnownTopology& t : kKnown) {
    if (t.hash == hash) return &t;
  }
  return nullptr;
}

const KnownTopology* find_topology(const char* name) {
  for (const KnownTopology& t : kKnown) {
    if (std::strcmp(t.name, name) == 0) return &t;
  }
  return nullptr;
}

}  // namespace suitkf::log
