// State files (state_file.h).
#include "robodyn/sim/state_file.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "robodyn/common/bounded_file.h"
#include "robodyn/common/error.h"
#include "robodyn/model/joint_kinematics.h"

namespace robodyn {

namespace {
using json = nlohmann::json;

VecX<double> read_vector(const json& doc, const char* key, int expected, const std::string& source,
                         const VecX<double>& fallback) {
  if (!doc.contains(key)) return fallback;
  const json& a = doc.at(key);
  if (!a.is_array()) throw Error(source + ": \"" + key + "\" must be an array of numbers");
  if (static_cast<long>(a.size()) != expected)
    throw Error(source + ": \"" + key + "\" has " + std::to_string(a.size()) + " entries; expected " +
                std::to_string(expected));
  VecX<double> x(expected);
  for (int i = 0; i < expected; ++i) {
    if (!a[i].is_number())
      throw Error(source + ": \"" + key + "\"[" + std::to_string(i) +
                  "] is not a number (NaN and infinity are not JSON numbers)");
    x[i] = a[i].get<double>();
    if (!std::isfinite(x[i])) throw Error(source + ": \"" + key + "\"[" + std::to_string(i) + "] is not finite");
  }
  return x;
}
}  // namespace

StateFileContents parse_state_file(const std::string& text, const Mechanism& m, const std::string& source) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    throw Error(source + ": not valid JSON: " + e.what());
  }
  if (!doc.is_object()) throw Error(source + ": expected a JSON object with q, v, vdot, tau");
  for (const auto& [key, value] : doc.items())
    if (key != "q" && key != "v" && key != "vdot" && key != "tau")
      throw Error(source + ": unknown key \"" + key + "\"; expected q, v, vdot, tau (lower case)");
  MechanismState<double> zero(m);
  const VecX<double> zero_v = VecX<double>::Zero(m.nv());
  StateFileContents out;
  out.q = read_vector(doc, "q", m.nq(), source, zero.q());
  for (const Joint& j : m.joints())
    if (!is_configuration_normalized(j, out.q.data() + j.q_index, 1e-9))
      throw Error(source + ": the quaternion of joint '" + j.name + "' (q[" + std::to_string(j.q_index) +
                  "..]) is not normalized; expected a unit quaternion");
  out.v = read_vector(doc, "v", m.nv(), source, zero_v);
  out.vdot = read_vector(doc, "vdot", m.nv(), source, zero_v);
  out.tau = read_vector(doc, "tau", m.nv(), source, zero_v);
  return out;
}

StateFileContents read_state_file(const std::string& path, const Mechanism& m) {
  return parse_state_file(read_bounded_file(path, "state file", std::size_t{64} << 20), m, path);
}

}  // namespace robodyn
