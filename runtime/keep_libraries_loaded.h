// Under AddressSanitizer, keeps every shared library loaded so far resident
// until the process exits; elsewhere does nothing.
//
// Why: LeakSanitizer reports at exit, after the Vulkan loader has dlclose()d
// the driver and layers it opened. A leak inside one of them then has frames
// with no module name, which no suppression can match, so a driver's own
// leak (Mesa 22.3.6-1+deb12u2's lavapipe leaks 128 bytes per device) would
// fail every test that touches Vulkan. Pinned, their frames keep their module
// names and tools/sanitizers/lsan.supp suppresses exactly those libraries.
#pragma once

namespace sdfc::rt {

void keep_loaded_libraries_resident();

}  // namespace sdfc::rt
