// Diagnostics for users' files: `path:line:col: error: message` with an optional hint.
// Every loader reports problems through these types; a user's bad input never reaches an assert.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace flotilla {

// A position in a text file. Lines and columns are 1-based; 0 means unknown.
struct SourceLocation {
  std::string path;
  int line = 0;
  int column = 0;
};

enum class Severity { kError, kWarning, kNote };

struct Diagnostic {
  Severity severity = Severity::kError;
  SourceLocation where;
  std::string message;
  std::string hint;  // optional "hint: ..." line printed after the message

  // "path:line:col: error: message" plus "\n  hint: ..." when a hint is present.
  std::string format() const;
};

// Thrown by loaders when a file cannot be used. what() is the formatted text of every diagnostic,
// one per line, so `catch (const std::exception& e) { print(e.what()); }` is always enough.
class LoadError : public std::runtime_error {
 public:
  explicit LoadError(std::vector<Diagnostic> diagnostics);
  LoadError(SourceLocation where, std::string message, std::string hint = {});

  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

// Collects diagnostics while a file is checked, so a user sees every error at once.
class DiagnosticSink {
 public:
  void error(SourceLocation where, std::string message, std::string hint = {});
  void warning(SourceLocation where, std::string message, std::string hint = {});
  void add(Diagnostic d) { diagnostics_.push_back(std::move(d)); }

  bool has_errors() const;
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  // Throws LoadError with all diagnostics (errors and warnings) when any error was reported.
  void throw_if_errors() const;

 private:
  std::vector<Diagnostic> diagnostics_;
};

// The closest candidate to `word` by edit distance, or "" when none is close ("did you mean"
// hints).
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

// The one hint for an unknown name or choice: "did you mean 'x'?" when a candidate is close, else
// "<label>: a, b, c" (the first 20, then ", ... (N in all)"), or "there are none" without
// candidates. Every loader's "unknown ..." error uses it.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates,
                         const std::string& label = "one of");

// A number for messages: the shortest of up to 6 significant digits ("12.5", "0.004", "1e+300").
std::string format_number(double v);

}  // namespace flotilla
