// What recomputing a log's hash chain costs (logs/chain_audit.hpp): a log read
// whole (LogFile::load, which audits it), then the same messages fed through a
// ChainAudit again, alone, RUNS times; medians of both.
//   bench_audit LOG [RUNS]   (e.g. a 60 s perceptive log: bench/bench_diff.sh records one)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "logs/chain_audit.hpp"
#include "logs/log_file.hpp"

using namespace terrace;

namespace {

double nowMs() { return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_audit LOG [RUNS]\n");
    return 2;
  }
  const std::string path = argv[1];
  const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  std::vector<double> load_ms, audit_ms;
  std::unique_ptr<LogFile> log;
  for (int r = 0; r < runs; ++r) {
    const double t0 = nowMs();
    log = LogFile::load(path);
    load_ms.push_back(nowMs() - t0);
  }
  if (!log->complete()) {
    std::fprintf(stderr, "%s\n", log->problem().describe(path).c_str());
    return 3;
  }
  std::uint64_t bytes = 0;
  for (const LogMessage& m : log->messages()) bytes += m.data.size();
  for (int r = 0; r < runs; ++r) {
    ChainAudit audit;
    audit.format(log->formatVersion());
    if (const KeyValues* d = log->metadata("terrace.digest_only")) audit.metadata("terrace.digest_only", *d);
    for (const LogChannel& c : log->channels()) audit.channel(c.id, c.topic);
    const double t0 = nowMs();
    for (const LogMessage& m : log->messages()) {
      if (m.channel == kHashChannelId) audit.checkpoint(m.log_time, m.data);
      else audit.message(m.channel, m.log_time, m.publish_time, m.data);
    }
    audit.result(*log->metadata("terrace.result"));
    audit_ms.push_back(nowMs() - t0);
    if (audit.finding().found) {
      std::fprintf(stderr, "the audit found: %s\n", audit.finding().what.c_str());
      return 3;
    }
  }
  const double a = median(audit_ms), l = median(load_ms);
  std::printf("%s: %zu messages, %.1f MB of payload, %zu checkpoints\n", path.c_str(), log->messages().size(), bytes / 1e6,
              log->checkpoints().size());
  std::printf("load (decompress, parse, audit): median %.1f ms over %d runs\n", l, runs);
  std::printf("the audit alone: median %.1f ms (%.2f GB/s; %.1f %% of the load)\n", a, bytes / 1e6 / a, 100.0 * a / l);
  return 0;
}
