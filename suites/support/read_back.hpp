#pragma once
// The range a test states when it reads back a value of a parameter tree: the loaders declare each
// key's valid range (tools/harness/params/param_tree.hpp requires one on every read); a test that
// compares a value it set, or one a loader has already checked, has no range of its own to add.
#include <cmath>

#include "tools/harness/params/param_tree.hpp"

namespace ttdyn::test {

inline const harness::Range kReadBack =
    harness::Range::between(-HUGE_VAL, HUGE_VAL, "a test reads back a value it compares");

}  // namespace ttdyn::test
