#include "xml_tree.hpp"

#include <expat.h>
#include <fmt/format.h>

#include <algorithm>

#include "file_buffer.hpp"

namespace cellmap::io {

const XmlNode* XmlNode::child(std::string_view n) const {
  for (const auto& c : children)
    if (c->name == n) return c.get();
  return nullptr;
}

const std::string* XmlNode::attribute(const std::string& n) const {
  const auto it = attributes.find(n);
  return it == attributes.end() ? nullptr : &it->second;
}

namespace {

struct Builder {
  XML_Parser parser;
  std::unique_ptr<XmlNode> root;
  std::vector<XmlNode*> open;
};

void on_start(void* data, const XML_Char* name, const XML_Char** attrs) {
  auto& b = *static_cast<Builder*>(data);
  auto node = std::make_unique<XmlNode>();
  node->name = name;
  node->line = static_cast<int>(XML_GetCurrentLineNumber(b.parser));
  for (int i = 0; attrs[i]; i += 2) node->attributes[attrs[i]] = attrs[i + 1];
  XmlNode* raw = node.get();
  if (b.open.empty()) b.root = std::move(node);
  else b.open.back()->children.push_back(std::move(node));
  b.open.push_back(raw);
}

void on_end(void* data, const XML_Char*) { static_cast<Builder*>(data)->open.pop_back(); }

void on_text(void* data, const XML_Char* s, int len) {
  auto& b = *static_cast<Builder*>(data);
  if (!b.open.empty()) b.open.back()->text.append(s, static_cast<std::size_t>(len));
}

}  // namespace

std::unique_ptr<XmlNode> parse_xml(std::string_view text, const std::string& file) {
  Builder b;
  b.parser = XML_ParserCreate(nullptr);
  if (!b.parser) fail(file, "cannot create an XML parser");
  XML_SetUserData(b.parser, &b);
  XML_SetElementHandler(b.parser, on_start, on_end);
  XML_SetCharacterDataHandler(b.parser, on_text);
  // In pieces: XML_Parse takes an int length.
  constexpr std::size_t kPiece = 1u << 28;
  bool ok = true;
  for (std::size_t at = 0; ok && (at < text.size() || at == 0); at += kPiece) {
    const std::size_t n = std::min(kPiece, text.size() - at);
    ok = XML_Parse(b.parser, text.data() + at, static_cast<int>(n), at + n >= text.size()) == XML_STATUS_OK;
    if (text.empty()) break;
  }
  const std::string why = ok ? "" : fmt::format("XML line {}, column {}: {}", XML_GetCurrentLineNumber(b.parser),
                                                XML_GetCurrentColumnNumber(b.parser) + 1,
                                                XML_ErrorString(XML_GetErrorCode(b.parser)));
  XML_ParserFree(b.parser);
  if (!ok) fail(file, why);
  if (!b.root) fail(file, "XML section has no element");
  return std::move(b.root);
}

}  // namespace cellmap::io
