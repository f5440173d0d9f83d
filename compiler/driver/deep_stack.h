// Runs a function on a thread with a stack deep enough for the compiler's
// recursive walks of the largest scene allowed: a list of ir::kMaxObjects
// stays one left-deep chain at -O0, and the emitters recurse down it. (As
// clang runs its front end on a thread with a larger stack.) Exceptions
// cross back to the caller.
#pragma once
#include <cstddef>
#include <functional>

namespace sdfc {

// Virtual address space, touched only as deep as the walk goes.
inline constexpr std::size_t kCompilerStackBytes = std::size_t{2} << 30;

void run_with_deep_stack(const std::function<void()>& work);

}  // namespace sdfc
