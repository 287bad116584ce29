#pragma once
// Small helpers shared by the KML and GML readers (pugixml). Internal to the core.

#include "parkbot/core/error.hpp"

#include <pugixml.hpp>

#include <array>
#include <cstring>
#include <string>
#include <vector>

namespace parkbot::detail {

/// Element name without its namespace prefix ("gml:Polygon" -> "Polygon").
inline const char* localName(const pugi::xml_node& node)
{
    const char* name = node.name();
    const char* colon = std::strrchr(name, ':');
    return colon ? colon + 1 : name;
}

inline bool isNamed(const pugi::xml_node& node, const char* name) { return std::strcmp(localName(node), name) == 0; }

/// First child element with that local name.
inline pugi::xml_node child(const pugi::xml_node& node, const char* name)
{
    for (pugi::xml_node c : node.children())
        if (c.type() == pugi::node_element && isNamed(c, name))
            return c;
    return {};
}

/// All descendants (depth first) with that local name. Iterative: a file of 200 000 nested
/// folders must not overflow the stack.
inline void descendants(const pugi::xml_node& root, const char* name, std::vector<pugi::xml_node>& out)
{
    pugi::xml_node n = root.first_child();
    while (n) {
        const bool element = n.type() == pugi::node_element;
        if (element && isNamed(n, name))
            out.push_back(n);
        if (element && n.first_child()) {
            n = n.first_child();
            continue;
        }
        while (n != root && !n.next_sibling())
            n = n.parent();
        if (n == root)
            return;
        n = n.next_sibling();
    }
}

/// Parses an XML document or throws with the parser's message and line.
inline pugi::xml_document parseXml(const std::string& content, const char* what)
{
    pugi::xml_document doc;
    const pugi::xml_parse_result r = doc.load_buffer(content.data(), content.size());
    if (!r) {
        std::size_t line = 1;
        for (std::ptrdiff_t i = 0; i < r.offset && i < static_cast<std::ptrdiff_t>(content.size()); ++i)
            if (content[static_cast<std::size_t>(i)] == '\n')
                ++line;
        throw Error(std::string("not valid ") + what + " XML at line " + std::to_string(line) + ": " + r.description());
    }
    return doc;
}

/// Tuples "x,y[,z] x,y[,z] ..." (KML, GML 2 coordinates) -> pairs (x, y).
std::vector<std::array<double, 2>> parseCoordinateTuples(const std::string& text, const std::string& where);
/// Flat list "a b a b ..." (GML 3 posList / pos), dimension 2 or 3 -> pairs (a, b).
std::vector<std::array<double, 2>> parsePosList(const std::string& text, int dimension, const std::string& where);

} // namespace parkbot::detail
