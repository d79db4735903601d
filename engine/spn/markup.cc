// Names of markup options (plan files and records use them).
#include "engine/spn/markup.h"

namespace flotilla::spn {

const char* to_string(ProxyDisplay d) {
  switch (d) {
    case ProxyDisplay::kNone:
      return "none";
    case ProxyDisplay::kRelevant:
      return "relevant";
    case ProxyDisplay::kAll:
      return "all";
  }
  return "none";
}

const char* to_string(InitiativeTrigger t) {
  switch (t) {
    case InitiativeTrigger::kNever:
      return "never";
    case InitiativeTrigger::kTimeout:
      return "timeout";
    case InitiativeTrigger::kImmediately:
      return "immediately";
  }
  return "never";
}

}  // namespace flotilla::spn
