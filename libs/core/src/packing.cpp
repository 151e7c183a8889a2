// Layer names for labels.
#include "tbc/core/packing.hpp"

#include "tbc/core/errors.hpp"

namespace tbc {

const char* layer_name(std::uint8_t label) {
  switch (label) {
    case kPore: return "pore";
    case kBondCoat: return "BC";
    case kOxide: return "TGO";
    case kTopCoat: return "TC";
  }
  throw InputError("unknown layer label " + std::to_string(label) + "; expected 0 (pore), 1 (BC), 2 (TGO) or 3 (TC)");
}

}  // namespace tbc
