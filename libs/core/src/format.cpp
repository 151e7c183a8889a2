// The project's number formatting (format.hpp).
#include "tbc/core/format.hpp"

#include <sstream>

namespace tbc {

std::string format_number(double v, int significant) {
  std::ostringstream s;
  s.precision(significant);
  s << v;
  return s.str();
}

}  // namespace tbc
