#include "bad_case.h"

namespace hb::test {

std::vector<BadCase> config_cases() {
  return {};
}

}  // namespace hb::test
