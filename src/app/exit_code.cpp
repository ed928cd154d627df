// main()'s mapping of errors to exit codes (exit_code.h).
#include "app/exit_code.h"

#include <system_error>

#include <new>

#include "core/error.h"

namespace unfurl {

ExitReport ReportFor(std::exception_ptr error) {
  try {
    std::rethrow_exception(error);
  } catch (const InputError& e) {
    return {2, e.what()};
  } catch (const SystemError& e) {
    return {3, e.what()};
  } catch (const std::bad_alloc&) {
    return {3, "error: out of memory"};
  } catch (const InternalError& e) {
    return {4, e.what()};
  } catch (const std::system_error& e) {
    // the system refused (a thread that cannot start, a folder that cannot be listed): the
    // machine's failure, as DESIGN.md's exit 3 says, with the system's own words
    return {3, std::string("error: ") + e.what()};
  } catch (const std::exception& e) {
    return {4, std::string("internal error: ") + e.what()};
  } catch (...) {
    return {4, "internal error: an exception that is not a std::exception"};
  }
}

}  // namespace unfurl
