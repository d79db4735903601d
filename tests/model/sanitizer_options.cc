// Sanitizer defaults for model_tests, so `ctest` under ASan needs no environment: the suppression
// of assimp's leak on malformed STL files, exactly as in tests/lsan_suppressions.txt (see there).
// Without sanitizers these functions are never called.

extern "C" {

// Full unwinding through libassimp (built without frame pointers), so the suppression can match.
__attribute__((used)) const char* __asan_default_options() {
  return "fast_unwind_on_malloc=0";
}

__attribute__((used)) const char* __lsan_default_suppressions() {
  return "leak:Assimp::BaseImporter::ReadFile\n";
}

}  // extern "C"
