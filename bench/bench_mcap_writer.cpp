// MCAP writer cost per message (benchmark, not a test): 1e6 x 100-byte
// messages into /dev/null, zstd-3 and uncompressed. Run: build/release/bench_mcap_writer
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "logs/mcap/mcap.hpp"

using namespace terrace::mcap;


int main() {
  constexpr int kN = 1000000;
  std::string payload(100, '\0');
  for (Compression c : {Compression::Zstd, Compression::None}) {
    WriterOptions o;
    o.compression = c;
    o.zstd_level = 3;
    // fd mode into /dev/null: the writer's own cost (encoding, index, CRC, zstd, write(2)),
    // without disk or page-cache effects and without memory mode's growing buffer.
    Writer w;
    w.open("/dev/null", o);
    w.addSchema({1, "terrace.State", "raw", ""});
    for (uint16_t ch = 1; ch <= 4; ++ch) w.addChannel({ch, 1, "/ch" + std::to_string(ch), "raw", {}});
    uint64_t lcg = 1;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < kN; ++i) {
      // telemetry-like payload: a counter, slowly varying fields and a few noisy bytes
      std::memcpy(payload.data(), &i, 4);
      for (int k = 4; k < 100; k += 8) payload[k] = static_cast<char>((i >> 6) + k);
      lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
      std::memcpy(payload.data() + 40, &lcg, 8);
      Message m;
      m.channel_id = static_cast<uint16_t>(1 + (i & 3));
      m.sequence = static_cast<uint32_t>(i);
      m.log_time = 500000ull * i;
      m.publish_time = m.log_time;
      m.data = payload;
      w.write(m);
    }
    w.close();
    const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / kN;
    std::printf("[perf] writer %s: %.1f ns/message (1e6 x 100-byte messages, incl. ~4 ns payload generation)\n",
                c == Compression::Zstd ? "zstd-3" : "none", ns);
    if (w.messageCount() != static_cast<uint64_t>(kN)) return 1;
  }
  return 0;
}

