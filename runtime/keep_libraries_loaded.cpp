#include "keep_libraries_loaded.h"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SDFC_ADDRESS_SANITIZER 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define SDFC_ADDRESS_SANITIZER 1
#endif

#ifdef SDFC_ADDRESS_SANITIZER
#include <cstddef>
#include <dlfcn.h>
#include <link.h>
#endif

namespace sdfc::rt {

void keep_loaded_libraries_resident() {
#ifdef SDFC_ADDRESS_SANITIZER
  // RTLD_NOLOAD opens nothing new: it takes one more reference to a library
  // already loaded (never released) and marks it RTLD_NODELETE, so the
  // loader's later dlclose() leaves it mapped.
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void*) -> int {
        if (info->dlpi_name != nullptr && info->dlpi_name[0] != '\0')
          dlopen(info->dlpi_name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
        return 0;
      },
      nullptr);
#endif
}

}  // namespace sdfc::rt
