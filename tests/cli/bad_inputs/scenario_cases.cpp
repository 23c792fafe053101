#include "bad_case.h"

namespace hb::test {

std::vector<BadCase> scenario_cases() {
  return {};
}

}  // namespace hb::test
