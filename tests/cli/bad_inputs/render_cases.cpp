#include "bad_case.h"

namespace hb::test {

std::vector<BadCase> render_cases() {
  return {};
}

}  // namespace hb::test
