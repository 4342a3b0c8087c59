#include "robodyn/dynamics/mimic_constraints.h"

#include <algorithm>

namespace robodyn {

template <typename T>
void add_mimic_groups(const Mechanism& m, ConstrainedDynamicsWorkspace<T>& w) {
  for (const MimicJoint& c : m.mimic_joints()) {
    const int vj = m.joint(c.joint_id).v_index, vm = m.joint(c.mimicked_id).v_index;
    w.T_J.emplace_back(6, 0);  // no constraint-force subspace: the row is written directly
    w.row_begin.push_back(w.row_begin.back() + 1);
    std::vector<int> dofs;
    for (int k : {vj, vm})
      for (int a = m.dof_ancestor_offsets()[k]; a < m.dof_ancestor_offsets()[k + 1]; ++a)
        dofs.push_back(m.dof_ancestors()[a]);
    std::sort(dofs.begin(), dofs.end());
    dofs.erase(std::unique(dofs.begin(), dofs.end()), dofs.end());
    w.path_dofs.push_back(std::move(dofs));
    w.k_cols.push_back({{vj, 1.0}, {vm, -c.multiplier}});
  }
}

template <typename T>
void mimic_constraints(MechanismState<T>& state, ConstrainedDynamicsWorkspace<T>& w) {
  const Mechanism& m = state.mechanism();
  const int first = static_cast<int>(m.loop_joints().size());
  for (size_t i = 0; i < m.mimic_joints().size(); ++i) {
    const MimicJoint& c = m.mimic_joints()[i];
    const Joint& j = m.joint(c.joint_id);
    const Joint& mimicked = m.joint(c.mimicked_id);
    const int row = w.row_begin[first + static_cast<int>(i)];
    w.K.row(row).setZero();
    w.K(row, j.v_index) = T(1);
    w.K(row, mimicked.v_index) = T(-c.multiplier);
    w.k[row] = T(0);
    w.e[row] = state.q()[j.q_index] - T(c.multiplier) * state.q()[mimicked.q_index] - T(c.offset);
  }
}

std::string constraint_group_name(const Mechanism& m, int group) {
  const int loops = static_cast<int>(m.loop_joints().size());
  return group < loops ? m.loop_joints()[group].name : m.mimic_joints()[group - loops].joint;
}

template void add_mimic_groups(const Mechanism&, ConstrainedDynamicsWorkspace<double>&);
template void add_mimic_groups(const Mechanism&, ConstrainedDynamicsWorkspace<Dual>&);
template void mimic_constraints(MechanismState<double>&, ConstrainedDynamicsWorkspace<double>&);
template void mimic_constraints(MechanismState<Dual>&, ConstrainedDynamicsWorkspace<Dual>&);

}  // namespace robodyn
