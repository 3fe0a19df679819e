// Defaults for AddressSanitizer builds of flypath (the asan and fuzz presets);
// empty in every other build. Options in ASAN_OPTIONS still take precedence.

#if defined(__SANITIZE_ADDRESS__)
#define FLYPATH_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FLYPATH_ADDRESS_SANITIZER 1
#endif
#endif

#ifdef FLYPATH_ADDRESS_SANITIZER
// `render` loads the image module (dlopen of OpenImageIO's libraries) on a
// thread of its own while the main thread goes on (render_command.cpp). With
// that, the sanitizer's interceptor of __tls_get_addr (GCC 12's libsanitizer,
// glibc 2.36) now and then records a garbage dynamic-TLS range for the main
// thread ("DTLS 14 at 0x37c0-0x8000048c2"), and the leak check at exit faults
// in its tracer ("Tracer caught signal 11", exit 134): 2 of 508 tests in one
// CI run, 2 of 90 renders of the test path in a loop, none in 200 with this
// default. Without the interceptor the leak check does not scan dynamic TLS,
// which can only add leak reports (fewer roots), never hide one.
extern "C" const char* __asan_default_options();  // the runtime's hook
extern "C" const char* __asan_default_options() {
    return "intercept_tls_get_addr=0";
}
#endif
