#include "warm_up.h"

#include <chrono>

#include "interface.h"

namespace sdfc::bench {

void warm_up_clocks(rt::Renderer& renderer, std::uint32_t width, std::uint32_t height, int frames) {
  const auto start = std::chrono::steady_clock::now();
  auto elapsed_ms = [&] { return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count(); };
  for (int done = 0; done < frames || elapsed_ms() < kWarmUpMs; ++done)
    renderer.render(width, height, iface::kViewShaded, 1, false);
}

}  // namespace sdfc::bench
