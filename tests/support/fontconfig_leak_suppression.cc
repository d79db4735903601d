// Sanitizer defaults for test binaries that draw charts in their own process (engine/plot), so
// `ctest` under ASan needs no environment: the font configuration fontconfig loads for PLplot's
// cairo driver stays allocated until exit (fontconfig 2.14, Debian 12). Listed in
// tests/lsan_suppressions.txt as well. A binary adds this file to its SOURCES (a static library
// would not link it: nothing references the symbol). Without sanitizers it is never called.

extern "C" {

// The name is the sanitizer runtime's hook, reserved on purpose.
// NOLINTNEXTLINE(bugprone-reserved-identifier,readability-identifier-naming)
__attribute__((used)) const char* __lsan_default_suppressions() {
  return "leak:libfontconfig.so\n";
}

}  // extern "C"
