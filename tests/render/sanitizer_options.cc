// Sanitizer defaults for the render tests, so `ctest` under ASan needs no environment: Mesa's
// OSMesa keeps a few small per-context allocations made in OSMesaMakeCurrent until exit (2 KB,
// the same on every run; Mesa 22.3, Debian 12). Listed in tests/lsan_suppressions.txt as well.
// Without sanitizers these functions are never called.

extern "C" {

__attribute__((used)) const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}

}  // extern "C"
