#pragma once
// scope: records its inputs u1…un at every log time; the run writes them as CSV (README, "Scopes").
// The block itself computes nothing: the simulator copies its inputs into the Context's log.
#include "blocks/framework/registry.hpp"

namespace blocksim {
BlockInfo scope_info();
}
