// This test program loads Mesa into its own process (mesa_backends_test.cpp), and every Mesa
// backend leaks at exit: inside libOSMesa, and for EGL inside swrast_dri.so, which Mesa has
// unloaded by the time LeakSanitizer looks, so its frames read "<unknown module>" and no
// suppression can name them. In a build with AddressSanitizer the program therefore starts
// with leak checks off, as a render worker does (harness/isolation/child_process.h);
// ASAN_OPTIONS=detect_leaks=1 turns them back on (docs/fuzzing-and-sanitizers.md).
#ifdef GLC_ADDRESS_SANITIZER

// Read by the ASan runtime before main, before ASAN_OPTIONS.
extern "C" const char* __asan_default_options() {
  return "detect_leaks=0";
}

#endif
