#include "bad_case.h"

namespace hb::test {

std::vector<BadCase> cli_option_cases() {
  return {};
}

}  // namespace hb::test
