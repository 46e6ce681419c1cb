#include "graph/slot_turned_off.h"

#include "base/error.h"

namespace dof {

bool slotTurnedOffBySet(const PassType& type, const PassSpec& spec,
                        const std::vector<SlotDecl>& declared, const std::string& slot,
                        SlotDir dir) {
  if (!spec.paramsBeforeSet || slotIndex(declared, slot, dir) >= 0) return false;
  try {
    const auto written = type.create(checkParams(type.params, *spec.paramsBeforeSet, {}));
    return slotIndex(written->slots(), slot, dir) >= 0;
  } catch (const InputError&) {
    return false;  // the file's own params are refused: nothing to compare with
  }
}

}  // namespace dof
