// Internal to the URDF parser: reading attributes of tinyxml2 elements into numbers, strings
// and vectors, with every problem reported as "FILE:LINE: <element …>: what; expected …".
// Not a public header (it exposes tinyxml2, which the model module links privately).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <tinyxml2.h>

#include "robodyn/common/printable.h"
#include "robodyn/model/urdf_document.h"

namespace robodyn::urdf_detail {

using tinyxml2::XMLElement;

using robodyn::printable;  // common/printable.h
using robodyn::quote_text;
/// The element's tag name, printable.
std::string tag_name(const XMLElement* element);

/// `<joint name="elbow">`, or `<origin> in <joint name="elbow">` for an unnamed element inside a
/// named one: how messages refer to an element.
std::string describe(const XMLElement* element);

/// Collects warnings and raises located errors for one source file.
class SourceContext {
 public:
  explicit SourceContext(std::string source) : source_(std::move(source)) {}

  const std::string& source() const { return source_; }

  /// Throws UrdfError "SOURCE:LINE: <element>: what".
  [[noreturn]] void fail(const XMLElement* element, std::string_view what) const;
  /// Throws UrdfError "SOURCE:LINE: what" (line 0: "SOURCE: what").
  [[noreturn]] void fail_at_line(int line, std::string_view what) const;

  /// Records "SOURCE:LINE: <element>: what".
  void warn(const XMLElement* element, std::string_view what);
  /// Records a complete one-line warning (e.g. the message of a caught UrdfError).
  void warn_message(std::string message) { warnings_.push_back(std::move(message)); }
  /// Records a warning about physical meaning (see UrdfDocument::physics_warnings), located at
  /// `element`, or a complete message located at `line`.
  void warn_physics(const XMLElement* element, std::string_view what);
  void warn_physics_message(std::string message, int line);
  const std::vector<UrdfDocument::PhysicsWarning>& physics_warnings() const { return physics_; }
  /// Records an element robodyn does not use; reported once per element name (see warnings()).
  void note_unsupported(const XMLElement* element);
  /// The warnings in the order they were first raised; unsupported-element notes come last.
  std::vector<std::string> warnings() const;

 private:
  struct Unsupported {
    int first_line = 0;
    std::string first_description;
    int count = 0;
  };
  std::string source_;
  std::vector<std::string> warnings_;
  std::vector<UrdfDocument::PhysicsWarning> physics_;
  std::map<std::string, Unsupported> unsupported_;
  std::vector<std::string> unsupported_order_;
};

/// The attribute's text, or none if absent.
std::optional<std::string> optional_attribute(const XMLElement* element, const char* name);
/// The attribute's text; an error if it is absent or (when `allow_empty` is false) empty.
std::string required_attribute(const SourceContext& context, const XMLElement* element,
                               const char* name, bool allow_empty = false);

/// A finite number; an error if absent or malformed.
double required_number(const SourceContext& context, const XMLElement* element, const char* name);
/// A finite number, or none if the attribute is absent; an error if malformed.
std::optional<double> optional_number(const SourceContext& context, const XMLElement* element,
                                      const char* name);
/// Exactly three finite numbers separated by whitespace; `fallback` if the attribute is absent.
Eigen::Vector3d vector3_or(const SourceContext& context, const XMLElement* element,
                           const char* name, const Eigen::Vector3d& fallback);
/// Exactly three finite numbers; an error if absent.
Eigen::Vector3d required_vector3(const SourceContext& context, const XMLElement* element,
                                 const char* name);
/// Exactly four finite numbers; an error if absent.
Eigen::Vector4d required_vector4(const SourceContext& context, const XMLElement* element,
                                 const char* name);

/// The only child element called `name`, or null if there is none; an error if there are two.
const XMLElement* unique_child(const SourceContext& context, const XMLElement* parent,
                               const char* name);
/// As unique_child, but an error if there is none.
const XMLElement* required_child(const SourceContext& context, const XMLElement* parent,
                                 const char* name);

}  // namespace robodyn::urdf_detail
