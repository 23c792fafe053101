#include "bad_case.h"

namespace hb::test {

std::vector<BadCase> level_cases() {
  return {};
}

}  // namespace hb::test
