#pragma once
// A small XML element tree, parsed with expat: enough for the XML section of an E57 file.
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace cellmap::io {

struct XmlNode {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;  // character data directly inside, CDATA included
  std::vector<std::unique_ptr<XmlNode>> children;
  int line = 0;

  const XmlNode* child(std::string_view n) const;  // first child of that name, or null
  const std::string* attribute(const std::string& n) const;
};

// Throws Error "FILE: XML line L, column C: reason" on malformed XML.
std::unique_ptr<XmlNode> parse_xml(std::string_view text, const std::string& file);

}  // namespace cellmap::io
