// rocket_microbench: Google Benchmark main with the build's context (ISA flags, CPU model).
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>

namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown";
}

std::string isa() {
#if defined(__AVX512F__)
  return "AVX-512";
#elif defined(__AVX2__) && defined(__FMA__)
  return "AVX2+FMA";
#elif defined(__AVX__)
  return "AVX";
#elif defined(__SSE2__)
  return "SSE2 (x86-64 baseline, no FMA)";
#else
  return "scalar";
#endif
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("isa", isa());
  benchmark::AddCustomContext("cpu_model", cpu_model());
#ifdef ROCKET_MICROBENCH_FLAGS
  benchmark::AddCustomContext("cxx_flags", ROCKET_MICROBENCH_FLAGS);
#endif
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
