// bench/machine.hpp: what every benchmark prints first, so that its numbers
// can be read: the CPU, the core count, the compiler and its flags.
#pragma once

#include <cstdio>
#include <fstream>
#include <string>
#include <thread>

#ifndef RANGECAST_BUILD_FLAGS
#define RANGECAST_BUILD_FLAGS "(unknown)"
#endif

namespace bench {

inline std::string cpu_model() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

inline std::string compiler() {
#ifdef __clang__
  return std::string("clang ") + __clang_version__;
#else
  return std::string("g++ ") + __VERSION__;
#endif
}

/// One line each: machine, compiler, flags, and the threads this run uses.
inline void print_machine(unsigned threads) {
  std::printf("machine:  %s, %u hardware threads\n", cpu_model().c_str(),
              std::thread::hardware_concurrency());
  std::printf("compiler: %s\n", compiler().c_str());
  std::printf("flags:    %s\n", RANGECAST_BUILD_FLAGS);
  std::printf("threads:  %u\n", threads);
}

} // namespace bench
