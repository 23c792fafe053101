#include "bad_case.h"

namespace hb::test {

std::vector<BadCase> output_clash_cases() {
  return {};
}

}  // namespace hb::test
