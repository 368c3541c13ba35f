/* Preloaded into the tests of an AddressSanitizer build (tests/CMakeLists.txt): keeps
 * Mesa's DRI driver (swrast_dri.so) loaded when libEGL_mesa closes it at eglTerminate.
 * Unloaded, the driver's globals vanish and LeakSanitizer reports the blocks they held as
 * leaks of an "<unknown module>" (2 x 56 bytes per process that rendered), which no
 * suppression can name; kept, they are reachable and nothing is reported. Every other
 * library closes as usual. Not instrumented itself: it loads before the ASan runtime. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <link.h>
#include <string.h>

int dlclose(void* handle) {
  struct link_map* map = 0;
  if (dlinfo(handle, RTLD_DI_LINKMAP, &map) == 0 && map && map->l_name &&
      strstr(map->l_name, "_dri.so")) {
    return 0;
  }
  static int (*real_dlclose)(void*) = 0;
  if (!real_dlclose) real_dlclose = (int (*)(void*))dlsym(RTLD_NEXT, "dlclose");
  return real_dlclose(handle);
}
