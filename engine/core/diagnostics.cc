// Formatting and collection of file diagnostics.
#include "engine/core/diagnostics.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace flotilla {
namespace {

const char* severity_name(Severity s) {
  switch (s) {
    case Severity::kError:
      return "error";
    case Severity::kWarning:
      return "warning";
    case Severity::kNote:
      return "note";
  }
  return "error";
}

std::string join(const std::vector<Diagnostic>& ds) {
  std::string out;
  for (const auto& d : ds) {
    if (!out.empty()) out += '\n';
    out += d.format();
  }
  return out;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

std::string Diagnostic::format() const {
  std::ostringstream os;
  os << (where.path.empty() ? "<input>" : where.path);
  if (where.line > 0) {
    os << ':' << where.line;
    if (where.column > 0) os << ':' << where.column;
  }
  os << ": " << severity_name(severity) << ": " << message;
  if (!hint.empty()) os << "\n  hint: " << hint;
  return os.str();
}

LoadError::LoadError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join(diagnostics)), diagnostics_(std::move(diagnostics)) {}

LoadError::LoadError(SourceLocation where, std::string message, std::string hint)
    : LoadError(std::vector<Diagnostic>{
          Diagnostic{Severity::kError, std::move(where), std::move(message), std::move(hint)}}) {}

void DiagnosticSink::error(SourceLocation where, std::string message, std::string hint) {
  diagnostics_.push_back({Severity::kError, std::move(where), std::move(message), std::move(hint)});
}

void DiagnosticSink::warning(SourceLocation where, std::string message, std::string hint) {
  diagnostics_.push_back(
      {Severity::kWarning, std::move(where), std::move(message), std::move(hint)});
}

bool DiagnosticSink::has_errors() const {
  return std::any_of(diagnostics_.begin(), diagnostics_.end(),
                     [](const Diagnostic& d) { return d.severity == Severity::kError; });
}

void DiagnosticSink::throw_if_errors() const {
  if (has_errors()) throw LoadError(diagnostics_);
}

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = word.size() / 2 + 2;  // only suggest reasonably close names
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates,
                         const std::string& label) {
  if (candidates.empty()) return "there are none";
  const std::string close = closest_match(word, candidates);
  if (!close.empty()) return "did you mean '" + close + "'?";
  constexpr std::size_t kListed = 20;
  std::string list;
  for (std::size_t i = 0; i < candidates.size() && i < kListed; ++i) {
    list += (i ? ", " : "") + candidates[i];
  }
  if (candidates.size() > kListed) {
    list += ", ... (" + std::to_string(candidates.size()) + " in all)";
  }
  return label + ": " + list;
}

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace flotilla
