// gl_errors_test.cpp makes an OSMesa context in this process, and libOSMesa leaks at exit
// (480 bytes in 5 blocks, allocated in OSMesaMakeCurrent and below). In a build with
// AddressSanitizer this program tells LeakSanitizer those leaks are Mesa's; any other leak still
// fails the program (docs/fuzzing-and-sanitizers.md).
#ifdef GLC_ADDRESS_SANITIZER

// Read by LeakSanitizer before it reports, besides any LSAN_OPTIONS=suppressions=FILE.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}

#endif
