// bench/peer.hpp: one render of Fidget's peer (bench/peers/fidget) on a
// Table 1 surface, in a process of its own, and the time it reports.
#pragma once

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

namespace bench {

inline std::optional<double> run_peer(const std::string& peer, const std::string& surface, int size,
                                      unsigned threads) {
  const std::string command = peer + " --surface " + surface + " --size " + std::to_string(size) +
                              " --threads " + std::to_string(threads) + " --reps 1 --warmup 1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return std::nullopt;
  char line[512];
  while (std::fgets(line, sizeof line, pipe.get())) {
    const std::string text(line);
    const auto at = text.find(" median_ms ");
    if (text.rfind("fidget", 0) == 0 && at != std::string::npos)
      return std::stod(text.substr(at + 11));
  }
  return std::nullopt;
}

} // namespace bench
