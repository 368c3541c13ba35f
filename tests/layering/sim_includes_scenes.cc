// Compiled with only the sim target's include roots by the layering/upward_include_fails
// test: the first include (sim's own) must resolve, the second (scenes, a module above sim)
// must not.
// clang-format off
#include "sim/model.h"
#include "scenes/world.h"
// clang-format on
