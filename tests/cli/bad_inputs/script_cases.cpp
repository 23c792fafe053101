#include "bad_case.h"

namespace hb::test {

std::vector<BadCase> script_cases() {
  return {};
}

}  // namespace hb::test
