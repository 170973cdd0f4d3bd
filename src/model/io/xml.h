// A small, tolerant XML reader for the model files of G+Smo: elements, attributes,
// text, comments, declarations and CDATA. It records line numbers for error messages.
// (None of the project's fixed dependencies parses XML.)
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace igacast::xml {

struct Element {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;  // concatenated character data directly inside this element
  std::vector<std::unique_ptr<Element>> children;
  int line = 0;

  const std::string* attribute(const std::string& key) const;
  std::vector<const Element*> childrenNamed(const std::string& n) const;
  const Element* firstChild(const std::string& n) const;
};

// Parses a whole document; throws std::runtime_error("line N: ...") on malformed input.
// Returns a synthetic root whose children are the document's top-level elements.
std::unique_ptr<Element> parse(const std::string& text);

}  // namespace igacast::xml
