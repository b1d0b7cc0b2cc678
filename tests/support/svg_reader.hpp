// The tests' reading of the SVGs apo writes: the document parsed by libxml2 (a real XML parser, so that a
// malformed file fails the test) into a small tree, and the look-ups the tests make: elements by class,
// numbers of attributes. Header-only; a test that includes it links LibXml2::LibXml2.
#pragma once

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace apo::testing {

/// One element: its name (without namespace prefix), attributes, text content and child elements.
struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;  ///< The concatenated text of the element and its descendants.
  std::vector<XmlElement> children;

  /// The attribute, or "" when it is absent.
  std::string attribute(const std::string& key) const {
    const auto it = attributes.find(key);
    return it == attributes.end() ? std::string() : it->second;
  }
  /// Whether its class attribute holds `token` among its space-separated names.
  bool has_class(const std::string& token) const {
    std::istringstream classes(attribute("class"));
    for (std::string c; classes >> c;)
      if (c == token) return true;
    return false;
  }
  /// Every descendant (not itself) for which `keep` holds, in document order.
  std::vector<const XmlElement*> find(const std::function<bool(const XmlElement&)>& keep) const {
    std::vector<const XmlElement*> out;
    for (const XmlElement& child : children) {
      if (keep(child)) out.push_back(&child);
      const auto below = child.find(keep);
      out.insert(out.end(), below.begin(), below.end());
    }
    return out;
  }
  /// Every descendant whose class holds `token`.
  std::vector<const XmlElement*> with_class(const std::string& token) const {
    return find([&](const XmlElement& e) { return e.has_class(token); });
  }
  /// The numbers of an attribute separated by spaces or commas ("1.5 -2" gives {1.5, -2}).
  std::vector<double> numbers(const std::string& key) const {
    std::string text = attribute(key);
    for (char& c : text)
      if (c == ',') c = ' ';
    std::istringstream in(text);
    std::vector<double> out;
    for (double x; in >> x;) out.push_back(x);
    return out;
  }
  double number(const std::string& key) const {
    const auto all = numbers(key);
    if (all.size() != 1)
      throw std::runtime_error("attribute " + key + " of <" + name + "> is not one number");
    return all.front();
  }
  Eigen::Vector3d vector3(const std::string& key) const {
    const auto all = numbers(key);
    if (all.size() != 3) throw std::runtime_error("attribute " + key + " of <" + name + "> is not 3 numbers");
    return {all[0], all[1], all[2]};
  }
};

namespace detail {

inline XmlElement to_element(xmlNode* node) {
  XmlElement out;
  out.name = reinterpret_cast<const char*>(node->name);
  for (xmlAttr* a = node->properties; a != nullptr; a = a->next) {
    xmlChar* value = xmlNodeListGetString(node->doc, a->children, 1);
    out.attributes[reinterpret_cast<const char*>(a->name)] =
        value ? reinterpret_cast<const char*>(value) : "";
    xmlFree(value);
  }
  xmlChar* text = xmlNodeGetContent(node);
  out.text = text ? reinterpret_cast<const char*>(text) : "";
  xmlFree(text);
  for (xmlNode* c = node->children; c != nullptr; c = c->next)
    if (c->type == XML_ELEMENT_NODE) out.children.push_back(to_element(c));
  return out;
}

}  // namespace detail

/// Parses an XML document (no network, no external DTD) and returns its root element. Throws
/// std::runtime_error when it is not well-formed.
inline XmlElement parse_xml(const std::string& text) {
  const std::unique_ptr<xmlDoc, void (*)(xmlDoc*)> doc(
      xmlReadMemory(text.data(), static_cast<int>(text.size()), "svg.xml", nullptr,
                    XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING),
      xmlFreeDoc);
  if (doc == nullptr || xmlDocGetRootElement(doc.get()) == nullptr)
    throw std::runtime_error("not a well-formed XML document");
  return detail::to_element(xmlDocGetRootElement(doc.get()));
}

}  // namespace apo::testing
