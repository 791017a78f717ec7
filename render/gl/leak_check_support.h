#pragma once
// Support for LeakSanitizer builds of programs that open a window. GLX unloads Mesa's DRI driver
// (swrast_dri.so) when the display closes at exit; the allocations its static data still holds
// then come from an unknown module, so LeakSanitizer reports them and no suppression can name
// them. Keeping the driver loaded keeps them reachable, and leak checking of tfwb's own code
// stays on.
namespace tfwb {

// In AddressSanitizer builds: takes one more reference on every loaded Mesa DRI driver, so it
// stays mapped until the process ends. Does nothing in other builds.
void keep_gl_drivers_loaded_for_leak_checks();

}  // namespace tfwb
