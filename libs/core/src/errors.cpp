// Top-level error handling of the tools: one clean line on stderr and a distinct exit code.
#include "tbc/core/errors.hpp"

#include <cstdio>
#include <exception>

namespace tbc {

int run_tool(const char* tool_name, int (*body)(int, char**), int argc, char** argv) {
  try {
    return body(argc, argv);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: error: %s\n", tool_name, e.what());
    return kExitInput;
  } catch (const IoError& e) {
    std::fprintf(stderr, "%s: I/O error: %s\n", tool_name, e.what());
    return kExitIo;
  } catch (const NumericalError& e) {
    std::fprintf(stderr, "%s: numerical error: %s\n", tool_name, e.what());
    return kExitNumerical;
  } catch (const Interrupted& e) {
    std::fprintf(stderr, "%s: interrupted: %s\n", tool_name, e.what());
    return 128 + e.signal();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", tool_name, e.what());
    return kExitInternal;
  }
}

}  // namespace tbc
