// Reading URDF attributes with located errors (see urdf_xml_reader.h).
#include "robodyn/model/urdf_xml_reader.h"

#include <charconv>
#include <cmath>

#include "robodyn/model/urdf_parser.h"

namespace robodyn::urdf_detail {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::vector<std::string_view> split_on_whitespace(std::string_view text) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && is_space(text[i])) ++i;
    const std::size_t start = i;
    while (i < text.size() && !is_space(text[i])) ++i;
    if (i > start) tokens.push_back(text.substr(start, i - start));
  }
  return tokens;
}

// Parses one token as a finite double; on failure returns why.
std::optional<std::string> parse_finite(std::string_view token, double& value) {
  std::string_view digits = token;
  if (digits.starts_with('+')) {
    digits.remove_prefix(1);  // from_chars rejects a leading '+'; "+-1" and "++1" stay bad
    if (digits.starts_with('-') || digits.starts_with('+')) return quote_text(token) + " is not a number";
  }
  const char* begin = digits.data();
  const char* end = digits.data() + digits.size();
  const auto [stop, error] = std::from_chars(begin, end, value, std::chars_format::general);
  if (error == std::errc::result_out_of_range) return quote_text(token) + " is out of range";
  if (error != std::errc() || stop != end || digits.empty()) {
    return quote_text(token) + " is not a number";
  }
  if (!std::isfinite(value)) return quote_text(token) + " is not finite";
  return std::nullopt;
}

// Parses exactly `count` numbers from attribute `name` of `element` into `out`.
void parse_numbers(const SourceContext& context, const XMLElement* element, const char* name,
                   const char* text, std::size_t count, double* out) {
  const std::vector<std::string_view> tokens = split_on_whitespace(text);
  const std::string attribute = std::string("attribute ") + name + "=" + quote_text(text);
  const std::string expected =
      count == 1 ? "expected a finite number" : "expected " + std::to_string(count) + " finite numbers";
  if (tokens.size() != count) {
    context.fail(element, attribute + " has " + std::to_string(tokens.size()) +
                              (tokens.size() == 1 ? " value; " : " values; ") + expected);
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (auto why = parse_finite(tokens[i], out[i])) context.fail(element, attribute + ": " + *why + "; " + expected);
  }
}

std::string location(const std::string& source, int line) {
  return line > 0 ? source + ":" + std::to_string(line) + ": " : source + ": ";
}

}  // namespace

std::string tag_name(const XMLElement* element) { return printable(element->Name()); }

std::string describe(const XMLElement* element) {
  auto own = [](const XMLElement* e) {
    std::string text = "<" + tag_name(e);
    for (const char* key : {"name", "link"}) {
      const char* value = e->Attribute(key);
      if (value != nullptr && *value != '\0') {
        text += std::string(" ") + key + "=" + quote_text(value);
        break;
      }
    }
    return text + ">";
  };
  std::string text = own(element);
  if (element->Attribute("name") == nullptr || *element->Attribute("name") == '\0') {
    for (const tinyxml2::XMLNode* up = element->Parent(); up != nullptr; up = up->Parent()) {
      const XMLElement* ancestor = up->ToElement();
      if (ancestor == nullptr) break;
      const char* name = ancestor->Attribute("name");
      if (name != nullptr && *name != '\0') {
        text += " in " + own(ancestor);
        break;
      }
    }
  }
  return text;
}

void SourceContext::fail(const XMLElement* element, std::string_view what) const {
  const int line = element->GetLineNum();
  throw UrdfError(location(source_, line) + describe(element) + ": " + std::string(what), source_, line);
}

void SourceContext::fail_at_line(int line, std::string_view what) const {
  throw UrdfError(location(source_, line) + std::string(what), source_, line);
}

void SourceContext::warn(const XMLElement* element, std::string_view what) {
  warnings_.push_back(location(source_, element->GetLineNum()) + describe(element) + ": " + std::string(what));
}

void SourceContext::warn_physics(const XMLElement* element, std::string_view what) {
  warn_physics_message(location(source_, element->GetLineNum()) + describe(element) + ": " + std::string(what),
                       element->GetLineNum());
}

void SourceContext::warn_physics_message(std::string message, int line) {
  warnings_.push_back(message);
  physics_.push_back({std::move(message), line});
}

void SourceContext::note_unsupported(const XMLElement* element) {
  const std::string name = tag_name(element);
  auto [it, inserted] = unsupported_.try_emplace(name);
  if (inserted) {
    it->second.first_line = element->GetLineNum();
    it->second.first_description = describe(element);
    unsupported_order_.push_back(name);
  }
  ++it->second.count;
}

std::vector<std::string> SourceContext::warnings() const {
  std::vector<std::string> all = warnings_;
  for (const std::string& name : unsupported_order_) {
    const Unsupported& u = unsupported_.at(name);
    std::string text = location(source_, u.first_line) + u.first_description +
                       ": element not used by robodyn, ignored";
    if (u.count > 1) text += " (" + std::to_string(u.count) + " occurrences, the first here)";
    all.push_back(std::move(text));
  }
  return all;
}

std::optional<std::string> optional_attribute(const XMLElement* element, const char* name) {
  const char* value = element->Attribute(name);
  if (value == nullptr) return std::nullopt;
  return std::string(value);
}

std::string required_attribute(const SourceContext& context, const XMLElement* element,
                               const char* name, bool allow_empty) {
  const char* value = element->Attribute(name);
  if (value == nullptr) {
    context.fail(element, std::string("missing attribute ") + name + "; expected <" + tag_name(element) +
                              " " + name + "=\"…\">");
  }
  if (!allow_empty && *value == '\0') {
    context.fail(element, std::string("empty attribute ") + name + "; expected a non-empty " + name);
  }
  return value;
}

double required_number(const SourceContext& context, const XMLElement* element, const char* name) {
  const char* text = element->Attribute(name);
  if (text == nullptr) {
    context.fail(element, std::string("missing attribute ") + name + "; expected " + name +
                              "=\"<finite number>\"");
  }
  double value = 0.0;
  parse_numbers(context, element, name, text, 1, &value);
  return value;
}

std::optional<double> optional_number(const SourceContext& context, const XMLElement* element,
                                      const char* name) {
  const char* text = element->Attribute(name);
  if (text == nullptr) return std::nullopt;
  double value = 0.0;
  parse_numbers(context, element, name, text, 1, &value);
  return value;
}

Eigen::Vector3d vector3_or(const SourceContext& context, const XMLElement* element, const char* name,
                           const Eigen::Vector3d& fallback) {
  const char* text = element->Attribute(name);
  if (text == nullptr) return fallback;
  Eigen::Vector3d value;
  parse_numbers(context, element, name, text, 3, value.data());
  return value;
}

Eigen::Vector3d required_vector3(const SourceContext& context, const XMLElement* element,
                                 const char* name) {
  const char* text = element->Attribute(name);
  if (text == nullptr) {
    context.fail(element, std::string("missing attribute ") + name + "; expected " + name +
                              "=\"x y z\" (3 finite numbers)");
  }
  Eigen::Vector3d value;
  parse_numbers(context, element, name, text, 3, value.data());
  return value;
}

Eigen::Vector4d required_vector4(const SourceContext& context, const XMLElement* element,
                                 const char* name) {
  const char* text = element->Attribute(name);
  if (text == nullptr) {
    context.fail(element, std::string("missing attribute ") + name + "; expected " + name +
                              "=\"a b c d\" (4 finite numbers)");
  }
  Eigen::Vector4d value;
  parse_numbers(context, element, name, text, 4, value.data());
  return value;
}

const XMLElement* unique_child(const SourceContext& context, const XMLElement* parent, const char* name) {
  const XMLElement* child = parent->FirstChildElement(name);
  if (child != nullptr) {
    if (const XMLElement* second = child->NextSiblingElement(name)) {
      context.fail(second, std::string("second <") + name + "> (the first is on line " +
                               std::to_string(child->GetLineNum()) + "); expected at most one");
    }
  }
  return child;
}

const XMLElement* required_child(const SourceContext& context, const XMLElement* parent, const char* name) {
  const XMLElement* child = unique_child(context, parent, name);
  if (child == nullptr) {
    context.fail(parent, std::string("missing <") + name + ">; expected one <" + name + "> inside <" +
                             tag_name(parent) + ">");
  }
  return child;
}

}  // namespace robodyn::urdf_detail
