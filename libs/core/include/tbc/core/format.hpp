// Numbers in messages, logs, tables and labels: one formatting rule for the whole project.
#pragma once
#include <string>

namespace tbc {

/// `v` with at most `significant` significant digits, as printf's %g writes it (an ostream's
/// default): "0.25", "1e-06", "1.83e+11", "nan", "inf". Six digits is %g's own default; messages
/// that quote a value from an input file use 10 so that it reads back as given.
std::string format_number(double v, int significant = 6);

}  // namespace tbc
