// A small XML reader for PNML P/T nets: elements, attributes (single or double quotes, spaces
// around '='), text, comments and declarations; <graphics>/<toolspecific> are skipped.
#include <algorithm>
#include <cctype>
#include <initializer_list>
#include <map>
#include <memory>

#include "engine/spn/pt_net.h"

namespace flotilla::spn {
namespace {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attrs;
  std::vector<std::unique_ptr<XmlElement>> children;
  std::string text;
  int line = 0;
  int column = 0;

  const XmlElement* child(const std::string& n) const {
    for (const auto& c : children) {
      if (c->name == n) return c.get();
    }
    return nullptr;
  }
};

class XmlReader {
 public:
  XmlReader(const std::string& text, const std::string& path, DiagnosticSink& sink)
      : s_(text), path_(path), sink_(sink) {
    line_starts_.push_back(0);
    for (std::size_t i = 0; i < s_.size(); ++i) {
      if (s_[i] == '\n') line_starts_.push_back(i + 1);
    }
  }

  std::unique_ptr<XmlElement> read_document() {
    skip_misc();
    if (at_end() || s_[pos_] != '<') return fail("expected an XML element");
    auto root = read_element(0);
    return root;
  }

 private:
  bool at_end() const { return pos_ >= s_.size(); }
  SourceLocation here() const {
    const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), pos_);
    const auto line = static_cast<int>(it - line_starts_.begin());
    return {path_, line, static_cast<int>(pos_ - *(it - 1)) + 1};
  }
  std::unique_ptr<XmlElement> fail(const std::string& msg) {
    if (!failed_) sink_.error(here(), msg);
    failed_ = true;
    return nullptr;
  }
  bool starts(const char* lit) const {
    return s_.compare(pos_, std::char_traits<char>::length(lit), lit) == 0;
  }
  void skip_space() {
    while (!at_end() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  // Whitespace, comments, <?...?> and <!...> declarations.
  void skip_misc() {
    for (;;) {
      skip_space();
      if (starts("<!--")) {
        const auto end = s_.find("-->", pos_ + 4);
        pos_ = end == std::string::npos ? s_.size() : end + 3;
      } else if (starts("<?") || starts("<!")) {
        const auto end = s_.find('>', pos_);
        pos_ = end == std::string::npos ? s_.size() : end + 1;
      } else {
        return;
      }
    }
  }
  std::string read_name() {
    const std::size_t b = pos_;
    while (!at_end() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_' ||
                         s_[pos_] == '-' || s_[pos_] == ':' || s_[pos_] == '.')) {
      ++pos_;
    }
    return s_.substr(b, pos_ - b);
  }
  static std::string unescape(const std::string& t) {
    std::string out;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] != '&') {
        out += t[i];
        continue;
      }
      const auto semi = t.find(';', i);
      const std::string ent = semi == std::string::npos ? "" : t.substr(i + 1, semi - i - 1);
      if (ent == "lt")
        out += '<';
      else if (ent == "gt")
        out += '>';
      else if (ent == "amp")
        out += '&';
      else if (ent == "quot")
        out += '"';
      else if (ent == "apos")
        out += '\'';
      else {
        out += '&';
        continue;
      }
      i = semi;
    }
    return out;
  }

  std::unique_ptr<XmlElement> read_element(int depth) {
    if (depth > 200) return fail("XML nested too deeply");
    auto e = std::make_unique<XmlElement>();
    const SourceLocation at = here();
    e->line = at.line;
    e->column = at.column;
    ++pos_;  // '<'
    e->name = read_name();
    if (e->name.empty()) return fail("expected an element name");
    for (;;) {
      skip_space();
      if (at_end()) return fail("unterminated element <" + e->name + ">");
      if (starts("/>")) {
        pos_ += 2;
        return e;
      }
      if (s_[pos_] == '>') {
        ++pos_;
        break;
      }
      const std::string key = read_name();
      if (key.empty()) return fail("bad attribute in <" + e->name + ">");
      skip_space();
      if (at_end() || s_[pos_] != '=') return fail("expected '=' after attribute '" + key + "'");
      ++pos_;
      skip_space();
      if (at_end() || (s_[pos_] != '"' && s_[pos_] != '\'')) {
        return fail("expected a quoted value for attribute '" + key + "'");
      }
      const char q = s_[pos_++];
      const auto end = s_.find(q, pos_);
      if (end == std::string::npos) return fail("unterminated attribute value");
      e->attrs[key] = unescape(s_.substr(pos_, end - pos_));
      pos_ = end + 1;
    }
    for (;;) {
      if (at_end()) return fail("missing </" + e->name + ">");
      if (starts("<!--") || starts("<?") || starts("<!")) {
        skip_misc();
        continue;
      }
      if (starts("</")) {
        const std::size_t tag = pos_;
        pos_ += 2;
        const std::string closing = read_name();
        skip_space();
        if (closing != e->name || at_end() || s_[pos_] != '>') {
          pos_ = tag;  // report at the closing tag
          return fail("expected </" + e->name + ">, found </" + closing + ">");
        }
        ++pos_;
        return e;
      }
      if (s_[pos_] == '<') {
        auto c = read_element(depth + 1);
        if (!c) return nullptr;
        e->children.push_back(std::move(c));
        continue;
      }
      const auto next = s_.find('<', pos_);
      const std::size_t stop = next == std::string::npos ? s_.size() : next;
      e->text += unescape(s_.substr(pos_, stop - pos_));
      pos_ = stop;
    }
  }

  const std::string& s_;
  std::string path_;
  DiagnosticSink& sink_;
  std::vector<std::size_t> line_starts_;
  std::size_t pos_ = 0;
  bool failed_ = false;
};

std::string trimmed(const std::string& t) {
  std::size_t b = 0;
  std::size_t e = t.size();
  while (b < e && std::isspace(static_cast<unsigned char>(t[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(t[e - 1]))) --e;
  return t.substr(b, e - b);
}

// The number in <X><text>N</text></X>, or `fallback` when X is absent.
std::optional<int> number_in(const XmlElement& parent, const char* child, int fallback,
                             const std::string& path, DiagnosticSink& sink) {
  const XmlElement* c = parent.child(child);
  if (!c) return fallback;
  const XmlElement* t = c->child("text");
  const std::string s = trimmed(t ? t->text : c->text);
  if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos) {
    sink.error({path, c->line, c->column},
               std::string("<") + child + "> must hold a whole number, got '" + s + "'");
    return std::nullopt;
  }
  return std::stoi(s);
}

// Elements of symmetric and high-level nets: a clear refusal instead of a wrong P/T reading.
bool is_coloured_element(const std::string& name) {
  return name == "type" || name == "hlinitialMarking" || name == "hlinscription" ||
         name == "condition" || name == "declaration" || name == "declarations";
}

// `c`, a child of `e`, must be one of `allowed` (graphics and tool data are always allowed).
bool check_child(const XmlElement& e, const XmlElement& c,
                 std::initializer_list<const char*> allowed, const std::string& path,
                 DiagnosticSink& sink) {
  if (c.name == "graphics" || c.name == "toolspecific") return true;
  for (const char* a : allowed) {
    if (c.name == a) return true;
  }
  if (is_coloured_element(c.name)) {
    sink.error({path, c.line, c.column},
               "<" + c.name +
                   "> belongs to a coloured (high-level) net: only P/T nets can be "
                   "imported");
  } else {
    sink.error({path, c.line, c.column},
               "unknown PNML element <" + c.name + "> in <" + e.name + ">");
  }
  return false;
}

void check_children(const XmlElement& e, std::initializer_list<const char*> allowed,
                    const std::string& path, DiagnosticSink& sink) {
  for (const auto& c : e.children) check_child(e, *c, allowed, path, sink);
}

// Places, transitions and arcs of `e` and its pages, checked in document order.
void collect(const XmlElement& e, std::vector<const XmlElement*>& places,
             std::vector<const XmlElement*>& transitions, std::vector<const XmlElement*>& arcs,
             const std::string& path, DiagnosticSink& sink) {
  for (const auto& c : e.children) {
    if (!check_child(e, *c, {"name", "page", "place", "transition", "arc"}, path, sink)) continue;
    if (c->name == "place") {
      check_children(*c, {"name", "initialMarking"}, path, sink);
      places.push_back(c.get());
    } else if (c->name == "transition") {
      check_children(*c, {"name"}, path, sink);
      transitions.push_back(c.get());
    } else if (c->name == "arc") {
      check_children(*c, {"name", "inscription"}, path, sink);
      arcs.push_back(c.get());
    } else if (c->name == "page") {
      collect(*c, places, transitions, arcs, path, sink);
    }
  }
}

}  // namespace

std::optional<PtNet> import_pnml(const std::string& text, const std::string& path,
                                 DiagnosticSink& sink) {
  const std::size_t errors_before = sink.diagnostics().size();
  XmlReader reader(text, path, sink);
  auto root = reader.read_document();
  if (!root) return std::nullopt;
  const XmlElement* net = root->name == "pnml" ? root->child("net") : nullptr;
  if (!net) {
    sink.error({path, root->line, root->column}, "not a PNML document (expected <pnml><net>)");
    return std::nullopt;
  }
  auto type = net->attrs.find("type");
  if (type == net->attrs.end() || type->second.find("ptnet") == std::string::npos) {
    const std::string found = type == net->attrs.end() ? "none" : "'" + type->second + "'";
    sink.error({path, net->line, net->column},
               "net type " + found +
                   " is not a P/T net: only P/T nets (type ...ptnet) can be "
                   "imported (coloured nets cannot)");
    return std::nullopt;
  }
  PtNet out;
  out.name = net->attrs.count("id") ? net->attrs.at("id") : "";
  std::vector<const XmlElement*> places, transitions, arcs;
  collect(*net, places, transitions, arcs, path, sink);
  std::map<std::string, int> place_index, transition_index;
  for (const XmlElement* p : places) {
    const std::string id = p->attrs.count("id") ? p->attrs.at("id") : "";
    if (id.empty() || place_index.count(id)) {
      sink.error({path, p->line, p->column}, id.empty() ? std::string("<place> needs an id")
                                                        : "duplicate place id '" + id + "'");
    }
    place_index[id] = static_cast<int>(out.places.size());
    out.places.push_back(id);
    out.initial.push_back(number_in(*p, "initialMarking", 0, path, sink).value_or(0));
  }
  for (const XmlElement* t : transitions) {
    const std::string id = t->attrs.count("id") ? t->attrs.at("id") : "";
    if (id.empty() || place_index.count(id) || transition_index.count(id)) {
      sink.error({path, t->line, t->column}, id.empty() ? std::string("<transition> needs an id")
                                                        : "duplicate node id '" + id + "'");
    }
    transition_index[id] = static_cast<int>(out.transitions.size());
    out.transitions.push_back(PtTransition{id, {}, {}});
  }
  for (const XmlElement* a : arcs) {
    const std::string src = a->attrs.count("source") ? a->attrs.at("source") : "";
    const std::string dst = a->attrs.count("target") ? a->attrs.at("target") : "";
    const auto w = number_in(*a, "inscription", 1, path, sink);
    if (!w) continue;
    if (place_index.count(src) && transition_index.count(dst)) {
      out.transitions[static_cast<std::size_t>(transition_index[dst])].pre.push_back(
          {place_index[src], *w});
    } else if (transition_index.count(src) && place_index.count(dst)) {
      out.transitions[static_cast<std::size_t>(transition_index[src])].post.push_back(
          {place_index[dst], *w});
    } else {
      sink.error({path, a->line, a->column},
                 "arc from '" + src + "' to '" + dst + "' does not join a place and a transition");
    }
  }
  if (sink.diagnostics().size() != errors_before) return std::nullopt;
  return out;
}

}  // namespace flotilla::spn
