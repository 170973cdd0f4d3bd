#include "model/io/xml.h"

#include <cctype>
#include <stdexcept>

#include <fmt/format.h>

namespace igacast::xml {

const std::string* Element::attribute(const std::string& key) const {
  const auto it = attributes.find(key);
  return it == attributes.end() ? nullptr : &it->second;
}

std::vector<const Element*> Element::childrenNamed(const std::string& n) const {
  std::vector<const Element*> out;
  for (const auto& c : children)
    if (c->name == n) out.push_back(c.get());
  return out;
}

const Element* Element::firstChild(const std::string& n) const {
  for (const auto& c : children)
    if (c->name == n) return c.get();
  return nullptr;
}

namespace {

class Parser {
 public:
  explicit Parser(const std::string& s) : s_(s) {}

  std::unique_ptr<Element> document() {
    auto root = std::make_unique<Element>();
    root->name = "#document";
    std::vector<Element*> stack{root.get()};
    while (pos_ < s_.size()) {
      if (s_[pos_] != '<') {
        const size_t end = s_.find('<', pos_);
        const size_t stop = end == std::string::npos ? s_.size() : end;
        stack.back()->text += decode(s_.substr(pos_, stop - pos_));
        advance(stop);
        continue;
      }
      if (starts("<!--")) {
        skipPast("-->");
      } else if (starts("<![CDATA[")) {
        const size_t b = pos_ + 9;
        const size_t e = s_.find("]]>", b);
        if (e == std::string::npos) fail("unterminated CDATA section");
        stack.back()->text += s_.substr(b, e - b);
        advance(e + 3);
      } else if (starts("<?")) {
        skipPast("?>");
      } else if (starts("<!")) {
        skipPast(">");
      } else if (starts("</")) {
        advance(pos_ + 2);
        const std::string n = name();
        skipSpace();
        expect('>');
        if (stack.size() < 2) fail(fmt::format("closing tag </{}> without an opening tag", n));
        if (stack.back()->name != n)
          fail(fmt::format("closing tag </{}> does not match <{}> opened on line {}", n,
                           stack.back()->name, stack.back()->line));
        stack.pop_back();
      } else {
        advance(pos_ + 1);
        auto el = std::make_unique<Element>();
        el->line = line_;
        el->name = name();
        bool selfClosing = false;
        while (true) {
          skipSpace();
          if (pos_ >= s_.size()) fail(fmt::format("unterminated tag <{}>", el->name));
          if (s_[pos_] == '/') {
            advance(pos_ + 1);
            expect('>');
            selfClosing = true;
            break;
          }
          if (s_[pos_] == '>') {
            advance(pos_ + 1);
            break;
          }
          const std::string key = name();
          skipSpace();
          expect('=');
          skipSpace();
          if (pos_ >= s_.size() || (s_[pos_] != '"' && s_[pos_] != '\''))
            fail(fmt::format("attribute {} of <{}> has no quoted value", key, el->name));
          const char q = s_[pos_];
          const size_t e = s_.find(q, pos_ + 1);
          if (e == std::string::npos) fail(fmt::format("unterminated value of attribute {}", key));
          el->attributes[key] = decode(s_.substr(pos_ + 1, e - pos_ - 1));
          advance(e + 1);
        }
        Element* raw = el.get();
        stack.back()->children.push_back(std::move(el));
        if (!selfClosing) stack.push_back(raw);
      }
    }
    if (stack.size() > 1)
      fail(fmt::format("element <{}> opened on line {} is never closed", stack.back()->name,
                       stack.back()->line));
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(fmt::format("line {}: {}", line_, what));
  }
  bool starts(const char* p) const {
    return s_.compare(pos_, std::char_traits<char>::length(p), p) == 0;
  }
  void advance(size_t to) {
    for (; pos_ < to && pos_ < s_.size(); ++pos_)
      if (s_[pos_] == '\n') ++line_;
  }
  void skipPast(const char* end) {
    const size_t e = s_.find(end, pos_);
    if (e == std::string::npos) fail(fmt::format("unterminated markup (missing '{}')", end));
    advance(e + std::char_traits<char>::length(end));
  }
  void skipSpace() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_])))
      advance(pos_ + 1);
  }
  void expect(char c) {
    if (pos_ >= s_.size() || s_[pos_] != c) fail(fmt::format("expected '{}'", c));
    advance(pos_ + 1);
  }
  std::string name() {
    const size_t b = pos_;
    while (pos_ < s_.size()) {
      const char c = s_[pos_];
      if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == ':' ||
          c == '.')
        ++pos_;
      else
        break;
    }
    if (pos_ == b) fail("expected a name");
    return s_.substr(b, pos_ - b);
  }
  static std::string decode(const std::string& t) {
    if (t.find('&') == std::string::npos) return t;
    std::string o;
    for (size_t i = 0; i < t.size(); ++i) {
      if (t[i] != '&') {
        o += t[i];
        continue;
      }
      const size_t e = t.find(';', i);
      const std::string ent = e == std::string::npos ? "" : t.substr(i + 1, e - i - 1);
      if (ent == "lt")
        o += '<';
      else if (ent == "gt")
        o += '>';
      else if (ent == "amp")
        o += '&';
      else if (ent == "quot")
        o += '"';
      else if (ent == "apos")
        o += '\'';
      else {
        o += '&';
        continue;
      }
      i = e;
    }
    return o;
  }

  const std::string& s_;
  size_t pos_ = 0;
  int line_ = 1;
};

}  // namespace

std::unique_ptr<Element> parse(const std::string& text) {
  return Parser(text).document();
}

}  // namespace igacast::xml
