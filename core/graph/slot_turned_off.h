#pragma once
// A --set that turns a pass' slot off: some passes declare a slot only with some params
// (normalize's coc input only with sky_fill), and the file's connections to such a slot go
// with it when a --set turns it off, where a slot no params of the file declare stays the
// file's mistake.
#include <string>

#include "graph/graph_file.h"
#include "graph/registry.h"

namespace dof {

// Whether a --set turned off the slot `slot` (of direction `dir`) of the pass `spec` of type
// `type`, whose set params declare `declared`: they do not, and the file's params do.
bool slotTurnedOffBySet(const PassType& type, const PassSpec& spec,
                        const std::vector<SlotDecl>& declared, const std::string& slot,
                        SlotDir dir);

}  // namespace dof
