// robodyn-bench: the paper's Table I on floating-base Atlas, robodyn side by side with
// MuJoCo. Google Benchmark's usual output first (any --benchmark_* flag works), then the
// comparison table (comparison_table.h). With --benchmark_format=json or csv the table goes
// to stderr so stdout stays machine-readable.
//
// Extra flag: --table_time=cpu|real picks the time the table reports. The default is the
// thread's CPU time: on these shared 2-core machines other processes preempt the benchmark
// and inflate wall-clock times (by 2x at a load average of 4), while CPU time counts the
// work done; on an idle machine the two agree.
#include <benchmark/benchmark.h>

#include <cstring>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "comparison_table.h"

int main(int argc, char** argv) {
  // Read our own flag and the output format before Google Benchmark consumes its flags.
  bool cpu_time = true;
  std::string format = "console";
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--table_time=", 0) == 0) {
      const std::string value = arg.substr(std::strlen("--table_time="));
      if (value != "real" && value != "cpu") {
        std::cerr << "robodyn-bench: --table_time must be real or cpu, got '" << value << "'\n";
        return 2;
      }
      cpu_time = value == "cpu";
      continue;
    }
    if (arg.rfind("--benchmark_format=", 0) == 0)
      format = arg.substr(std::strlen("--benchmark_format="));
    args.push_back(argv[i]);
  }
  int n = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;

  robodyn::bench::ComparisonTable table;
  robodyn::bench::ComparisonReporter reporter(
      std::unique_ptr<benchmark::BenchmarkReporter>(benchmark::CreateDefaultDisplayReporter()),
      table, cpu_time);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();

  if (!table.empty()) {
    std::ostream& out = format == "console" ? std::cout : std::cerr;
    out << "\n"
        << table.format(std::string("Atlas, floating base, fixed joints merged: median ") +
                        (cpu_time ? "CPU" : "wall-clock") + " time per call");
  }
  return 0;
}
