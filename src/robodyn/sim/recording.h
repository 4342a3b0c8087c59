// Recording trajectories to files and reading them back. Two formats, chosen by the file
// name (".csv" → CSV, anything else → JSON lines):
//   CSV         line 1: t,q:<q name>…,v:<v name>…,s:<index>…   (the mechanism's coordinate
//               names, joint.h's pattern); then one line per sample, full double precision.
//   JSON lines  line 1: {"format":"robodyn-trajectory","version":1,"mechanism":NAME,
//               "q_names":[…],"v_names":[…],"ns":N}; then one object per sample:
//               {"t":…,"q":[…],"v":[…],"s":[…]}.
// Units: SI (s, rad, m, rad/s, m/s); s = contact friction states (m).
#pragma once

#include <fstream>
#include <string>
#include <vector>

#include "robodyn/sim/simulate.h"

namespace robodyn {

enum class TrajectoryFormat { csv, json_lines };
TrajectoryFormat trajectory_format_for(const std::string& path);

/// Streams samples to a file. Every failure — the file cannot be opened, a write or the final
/// flush fails (a full disk) — throws robodyn::Error naming the file as incomplete, so a
/// recording is either whole or reported as partial, never silently truncated. Samples are
/// whole lines: a run stopped by a signal (robodyn/common/interrupt.h) ends after its last
/// complete sample once finish() is called.
class TrajectoryWriter {
 public:
  TrajectoryWriter(const std::string& path, const Mechanism& mechanism, int ns);
  void write(double t, const VecX<double>& q, const VecX<double>& v, const VecX<double>& s);
  /// Flushes and closes the file; throws if anything written did not reach it.
  void finish();
  TrajectoryFormat format() const { return format_; }
  long samples() const { return samples_; }

 private:
  void check(const char* what);
  std::string path_;
  long samples_ = 0;
  std::ofstream out_;
  TrajectoryFormat format_;
  int nq_, nv_, ns_;
};

void write_trajectory(const std::string& path, const Mechanism& mechanism, const Trajectory<double>& trajectory);

struct RecordedTrajectory {
  std::string mechanism;  ///< name (JSON lines only)
  std::vector<std::string> q_names, v_names;
  int ns = 0;
  Trajectory<double> trajectory;
};

/// Reads either format; robodyn::Error "FILE:LINE: what; expected …" on bad input.
RecordedTrajectory read_trajectory(const std::string& path);

}  // namespace robodyn
