// terrace verify · diff · info · export · replay · golden update
#include <google/protobuf/reflection.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

#include "cli/commands.hpp"
#include "check/requirements.hpp"
#include "cli/grid_export.hpp"
#include "logs/manifest.hpp"
#include "engine/scenario/scenario.hpp"
#include "logs/compare.hpp"
#include "logs/log_file.hpp"
#include "logs/log_seek.hpp"
#include "logs/signature.hpp"
#include "report/png.hpp"
#include "replay/replay.hpp"
#include "replay/verify.hpp"
#include "run/json.hpp"
#include "run/run.hpp"

namespace terrace {
namespace {

namespace fs = std::filesystem;
using google::protobuf::FieldDescriptor;
using google::protobuf::Message;

// Loads a log for a command; prints why and returns null when it cannot be
// used at all. A truncated log loads (its complete chunks are usable).
std::unique_ptr<LogFile> openLog(const std::string& cmd, const std::string& path, bool keep_messages = true) {
  try {
    return LogFile::load(path, keep_messages);
  } catch (const std::exception& e) {
    std::cerr << "terrace " << cmd << ": " << e.what() << "\n";
    return nullptr;
  }
}

bool reportProblem(const std::string& cmd, const LogFile& log) {
  if (log.complete()) return false;
  std::cerr << "terrace " << cmd << ": " << log.problem().describe(log.path()) << "\n";
  return true;
}

// One field value as JSON text: numbers as numbers (NaN/inf as null), strings
// quoted, enums by name, bytes in base64 (as protobuf's JSON mapping has them).
std::string jsonScalar(const Message& m, const FieldDescriptor* f, int i) {
  const auto* r = m.GetReflection();
  const bool rep = f->is_repeated();
  switch (f->cpp_type()) {
    case FieldDescriptor::CPPTYPE_DOUBLE: return jsonNumber(rep ? r->GetRepeatedDouble(m, f, i) : r->GetDouble(m, f));
    case FieldDescriptor::CPPTYPE_FLOAT: return jsonNumber(rep ? r->GetRepeatedFloat(m, f, i) : r->GetFloat(m, f));
    case FieldDescriptor::CPPTYPE_BOOL: return (rep ? r->GetRepeatedBool(m, f, i) : r->GetBool(m, f)) ? "true" : "false";
    case FieldDescriptor::CPPTYPE_INT32: return std::to_string(rep ? r->GetRepeatedInt32(m, f, i) : r->GetInt32(m, f));
    case FieldDescriptor::CPPTYPE_INT64: return std::to_string(rep ? r->GetRepeatedInt64(m, f, i) : r->GetInt64(m, f));
    case FieldDescriptor::CPPTYPE_UINT32: return std::to_string(rep ? r->GetRepeatedUInt32(m, f, i) : r->GetUInt32(m, f));
    case FieldDescriptor::CPPTYPE_UINT64: return std::to_string(rep ? r->GetRepeatedUInt64(m, f, i) : r->GetUInt64(m, f));
    case FieldDescriptor::CPPTYPE_ENUM: {
      const auto* e = rep ? r->GetRepeatedEnum(m, f, i) : r->GetEnum(m, f);
      return jsonEscape(e->name());
    }
    case FieldDescriptor::CPPTYPE_STRING: {
      const std::string v = rep ? r->GetRepeatedString(m, f, i) : r->GetString(m, f);
      return jsonEscape(f->type() == FieldDescriptor::TYPE_BYTES ? base64(v) : v);
    }
    case FieldDescriptor::CPPTYPE_MESSAGE: break;
  }
  return "null";
}

// One message as (column, value) pairs for CSV: repeated fields as name[i],
// nested messages as parent.child.
void flatten(const Message& m, const std::string& prefix, std::vector<std::pair<std::string, std::string>>& out) {
  const auto* d = m.GetDescriptor();
  const auto* r = m.GetReflection();
  for (int k = 0; k < d->field_count(); ++k) {
    const FieldDescriptor* f = d->field(k);
    const std::string name = prefix + f->name();
    const bool nested = f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE;
    if (f->is_repeated()) {
      for (int i = 0; i < r->FieldSize(m, f); ++i) {
        const std::string n = name + "[" + std::to_string(i) + "]";
        if (nested) flatten(r->GetRepeatedMessage(m, f, i), n + ".", out);
        else out.emplace_back(n, jsonScalar(m, f, i));
      }
    } else if (nested) {
      flatten(r->GetMessage(m, f), name + ".", out);
    } else {
      out.emplace_back(name, jsonScalar(m, f, 0));
    }
  }
}

// One message as a JSON object: repeated fields as arrays, nested messages as
// objects, every field present (defaults included), in declaration order.
void writeJson(const Message& m, JsonWriter& j) {
  const auto* d = m.GetDescriptor();
  const auto* r = m.GetReflection();
  j.begin();
  for (int k = 0; k < d->field_count(); ++k) {
    const FieldDescriptor* f = d->field(k);
    const bool nested = f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE;
    j.key(f->name());
    if (f->is_repeated()) {
      j.beginArray();
      for (int i = 0; i < r->FieldSize(m, f); ++i) {
        if (nested) writeJson(r->GetRepeatedMessage(m, f, i), j);
        else j.raw(jsonScalar(m, f, i));
      }
      j.endArray();
    } else if (nested) {
      writeJson(r->GetMessage(m, f), j);
    } else {
      j.raw(jsonScalar(m, f, 0));
    }
  }
  j.end();
}

std::string csvCell(const std::string& v) {
  // Strings arrive JSON-quoted; CSV wants "" for an inner quote.
  if (v.size() >= 2 && v.front() == '"') {
    std::string s = "\"";
    for (std::size_t i = 1; i + 1 < v.size(); ++i) s += v[i] == '"' ? "\"\"" : std::string(1, v[i]);
    return s + "\"";
  }
  return v == "null" ? "" : v;
}

}  // namespace

int verifyCommand(const std::string& log_path, const std::string& golden_path, const std::string& manifest_path,
                  const std::string& mode) {
  const auto log = openLog("verify", log_path);
  const auto golden = openLog("verify", golden_path);
  if (!log || !golden) return kExitBadLog;
  // Both reported, then refused.
  const bool bad_log = reportProblem("verify", *log), bad_golden = reportProblem("verify", *golden);
  if (bad_log || bad_golden) return kExitBadLog;
  for (const auto* l : {log.get(), golden.get()})
    if (l->metadata("terrace.signature")) std::cout << "verify: " << l->path() << ": " << signatureLine(*l) << "\n";
  Tolerances tol = defaultTolerances(), replay_tol = defaultReplayTolerances();
  const std::string mpath = manifest_path.empty() ? (fs::path(golden_path).parent_path() / "MANIFEST.yaml").string() : manifest_path;
  try {
    const Manifest m = loadManifest(mpath);
    if (const GoldenEntry* e = m.find(fs::path(golden_path).filename().string())) {
      tol = e->tolerances;
      replay_tol = e->replay_tolerances;
    }
  } catch (const std::exception& e) {
    std::cerr << "terrace verify: " << e.what() << "\n";
    return kExitBadInput;
  }
  return verifyLogs(*log, *golden, tol, replay_tol, mode, std::cout);
}

namespace {

void printChannelDivergences(const LogFile& a, const LogFile& b, std::ostream& out) {
  const std::vector<ChannelDivergence> chans = channelDivergences(a, b, defaultTolerances());
  if (chans.empty()) return;
  out << "per-channel divergence (messages paired in order; error: the largest absolute difference over floating-point fields; "
         "tolerance: the closed-loop one of golden/MANIFEST.yaml's defaults):\n";
  char line[512];
  std::snprintf(line, sizeof line, "  %-28s %15s %10s %12s %10s %10s %11s %12s\n", "channel", "messages a/b", "differ", "first [s]",
                "max error", "at [s]", "tolerance", "over from [s]");
  out << line;
  for (const ChannelDivergence& c : chans) {
    const std::string counts = std::to_string(c.count_a) + "/" + std::to_string(c.count_b);
    const auto t = [](Time x) { return x < 0 ? std::string("-") : std::to_string(toSeconds(x)).substr(0, 8); };
    char err[32], tol[32];
    std::snprintf(err, sizeof err, "%.3g", c.max_error);
    std::snprintf(tol, sizeof tol, "%.3g", c.tolerance);
    std::snprintf(line, sizeof line, "  %-28s %15s %10s %12s %10s %10s %11s %12s\n", c.topic.c_str(), counts.c_str(),
                  c.digest_only ? "digest" : std::to_string(c.differing).c_str(), t(c.first).c_str(), c.digest_only ? "-" : err,
                  t(c.max_at).c_str(), tol, c.over ? (t(c.first_over) + " (" + std::to_string(c.over) + ")").c_str() : "-");
    out << line;
  }
}

}  // namespace

int diffCommand(const std::string& a_path, const std::string& b_path, bool first_only) {
  // Same build: find the first divergent window by seeking through the hash
  // checkpoints; the full logs are read only for the per-channel summary.
  // Both chains recomputed first (a stored hash that disagrees with the bytes is a corrupt log, not a
  // verdict), side by side: reading a log is decompressing it, and there are two cores.
  std::unique_ptr<LogFile> audited_b;
  std::thread other([&] { audited_b = openLog("diff", b_path, false); });
  const auto audited_a = openLog("diff", a_path, false);
  other.join();
  for (const auto* audited : {audited_a.get(), audited_b.get()})
    if (!audited || reportProblem("diff", *audited)) return kExitBadLog;
  std::optional<Divergence> seek;
  SeekStats stats;
  try {
    seek = seekFirstDivergence(a_path, b_path, &stats);
  } catch (const std::exception& e) {
    std::cerr << "terrace diff: " << e.what() << "\n";
    return kExitBadLog;
  }
  if (seek) {
    char how[160];
    std::snprintf(how, sizeof how, " (found by seeking: %d checkpoints compared, %zu of %zu chunks decoded)", stats.probes,
                  stats.chunks_decoded, stats.chunks_total);
    if (!seek->found) {
      std::cout << "diff: OK — " << a_path << " matches " << b_path << " bit for bit" << how << "\n";
      return kExitOk;
    }
    std::cout << "diff: FAILED — " << formatDivergence(*seek, "a", "b") << how << "\n" << std::flush;
    if (first_only) return kExitDiffers;
  }
  const auto a = openLog("diff", a_path);
  const auto b = openLog("diff", b_path);
  if (!a || !b) return kExitBadLog;
  const bool bad_a = reportProblem("diff", *a), bad_b = reportProblem("diff", *b);
  if (bad_a || bad_b) return kExitBadLog;
  int rc = kExitDiffers;
  if (!seek) {
    const bool same_build = platformDifferences(a->platformKey(), b->platformKey()).empty();
    rc = compareAndReport("diff", *a, *b, "a", "b", defaultTolerances(), same_build, std::cout);
    if (rc != kExitDiffers || first_only) return rc;
  }
  printChannelDivergences(*a, *b, std::cout);
  return rc;
}

int infoCommand(const std::string& path, bool json) {
  const auto log = openLog("info", path);
  if (!log) return kExitBadLog;
  const double t0 = toSeconds(log->messages().empty() ? 0 : log->messages().front().log_time);
  const double t1 = toSeconds(log->messages().empty() ? 0 : log->messages().back().log_time);
  if (json) {
    JsonWriter j;
    j.begin();
    j.field("path", path);
    j.field("status", std::string(toString(log->problem().status)));
    if (!log->complete()) j.field("problem", log->problem().describe(path));
    j.field("messages", static_cast<std::uint64_t>(log->messages().size()));
    j.field("chunks", log->chunkCount());
    j.field("start_s", t0);
    j.field("end_s", t1);
    j.field("hash", log->hash());
    {
      const SignatureCheck sig = checkSignature(*log);
      j.key("signature");
      j.begin();
      j.field("present", sig.present);
      j.field("valid", sig.valid);
      if (sig.present) {
        j.field("signer", sig.signer);
        j.field("key_id", sig.key_id);
        j.field("public_key", sig.public_key);
      }
      j.field("what", sig.what);
      j.end();
    }
    j.key("channels");
    j.begin();
    for (const LogChannel& c : log->channels()) j.field(c.topic, log->digestOnly(c.topic) ? log->digestedCount(c.topic) : c.count);
    j.end();
    j.key("digest_only");
    j.beginArray();
    for (const auto& t : log->digestOnlyTopics()) j.value(t);
    j.endArray();
    j.key("fingerprint");
    j.begin();
    if (const KeyValues* fp = log->metadata("terrace.fingerprint"))
      for (const auto& [k, v] : *fp) j.field(k, v);
    j.end();
    j.end();
    std::cout << j.str() << "\n";
  } else {
    std::printf("log:        %s\n", path.c_str());
    std::printf("status:     %s\n", log->complete() ? "complete" : log->problem().describe(path).c_str());
    std::printf("scenario:   %s (%s), seed %s, origin %s\n", log->metadataValue("terrace.run", "scenario_name").c_str(),
                log->metadataValue("terrace.run", "scenario_path").c_str(), log->metadataValue("terrace.run", "seed").c_str(),
                log->metadataValue("terrace.run", "origin").c_str());
    std::printf("time span:  %.6f s .. %.6f s (%.3f s)\n", t0, t1, t1 - t0);
    std::printf("messages:   %zu (%zu hash checkpoints)\n", log->messages().size(), log->checkpoints().size());
    std::printf("hash:       %s%s\n", log->hash().c_str(), log->complete() ? " (recomputed)" : " (last complete checkpoint)");
    std::printf("signature:  %s\n", signatureLine(*log).c_str());
    std::printf("channels:\n");
    for (const LogChannel& c : log->channels()) {
      const bool digest = log->digestOnly(c.topic);
      std::printf("  %5u  %-28s %-24s %10llu%s\n", c.id, c.topic.c_str(), c.schema_name.c_str(),
                  static_cast<unsigned long long>(digest ? log->digestedCount(c.topic) : c.count),
                  digest ? "  (digest only: hashed, bytes not kept)" : "");
    }
    std::printf("fingerprint:\n");
    if (const KeyValues* fp = log->metadata("terrace.fingerprint"))
      for (const auto& [k, v] : *fp) std::printf("  %-20s %s\n", k.c_str(), v.c_str());
  }
  if (!log->complete()) {
    std::cerr << "terrace info: " << log->problem().describe(path) << "\n";
    return kExitBadLog;
  }
  return kExitOk;
}

int exportCommand(const std::string& path, const ExportOptions& o) {
  const std::string &channel = o.channel, &format = o.format, &output = o.output;
  if (o.layer.empty() && format != "csv" && format != "jsonl") {
    std::cerr << "terrace export: --format must be csv or jsonl (png needs --layer)\n";
    return kExitBadInput;
  }
  const auto log = openLog("export", path);
  if (!log) return kExitBadLog;
  const LogChannel* ch = log->channelByTopic(channel);
  if (!ch) {
    if (reportProblem("export", *log)) return kExitBadLog;  // the channel may be in the part that is lost
    std::cerr << "terrace export: " << path << " has no channel '" << channel << "'; it has:";
    for (const auto& c : log->channels()) std::cerr << " " << c.topic;
    std::cerr << "\n";
    return kExitBadInput;
  }
  if (log->digestOnly(channel)) {
    std::cerr << "terrace export: " << path << " keeps '" << channel
              << "' as window digests only (a thinned log): its messages were hashed, their bytes not written\n";
    return kExitBadInput;
  }
  if (!o.layer.empty()) {
    const int rc = exportGridLayer(*log, *ch, {o.layer, format, o.time_s, output});
    if (rc == kExitOk && reportProblem("export", *log)) return kExitBadLog;
    return rc;
  }
  std::ofstream file;
  if (!output.empty()) {
    file.open(output, std::ios::trunc);
    if (!file) {
      std::cerr << "terrace export: cannot write " << output << "\n";
      return kExitBadInput;
    }
  }
  std::ostream& os = output.empty() ? std::cout : file;
  // JSON lines: one object per message, the log's own fields under log_*
  // names (no terrace or Foxglove schema has a field starting with log_) and
  // the message under "message", so nothing the message holds can collide.
  std::vector<std::string> columns;
  std::map<std::string, std::size_t> column_index;
  std::vector<std::vector<std::pair<std::string, std::string>>> rows;
  std::vector<const LogMessage*> metas;
  for (const LogMessage& m : log->messages()) {
    if (m.channel != ch->id) continue;
    auto msg = log->decode(m);
    if (!msg) {
      std::cerr << "terrace export: cannot decode message " << m.sequence << " of " << channel << "\n";
      return kExitBadLog;
    }
    if (format == "jsonl") {
      JsonWriter j;
      j.begin();
      j.field("log_time_ns", static_cast<std::int64_t>(m.log_time));
      j.field("log_publish_time_ns", static_cast<std::int64_t>(m.publish_time));
      j.field("log_sequence", static_cast<std::uint64_t>(m.sequence));
      j.field("log_topic", channel);
      j.key("message");
      writeJson(*msg, j);
      j.end();
      os << j.str() << "\n";
      continue;
    }
    std::vector<std::pair<std::string, std::string>> cells;
    flatten(*msg, "", cells);
    for (const auto& [k, v] : cells)
      if (column_index.emplace(k, columns.size()).second) columns.push_back(k);
    rows.push_back(std::move(cells));
    metas.push_back(&m);
  }
  if (format == "csv") {
    os << "log_time_ns,log_publish_time_ns,log_sequence";
    for (const auto& c : columns) os << "," << c;
    os << "\n";
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const LogMessage& m = *metas[r];
    std::vector<std::string> line(columns.size());
    for (const auto& [k, v] : rows[r]) line[column_index[k]] = csvCell(v);
    os << m.log_time << "," << m.publish_time << "," << m.sequence;
    for (const auto& v : line) os << "," << v;
    os << "\n";
  }
  if (reportProblem("export", *log)) return kExitBadLog;
  return kExitOk;
}

int replayCommand(const std::string& path, const std::string& record) {
  const auto log = openLog("replay", path);
  if (!log) return kExitBadLog;
  if (reportProblem("replay", *log)) return kExitBadLog;
  try {
    const ReplayResult r = replayLog(*log, record);
    if (r.divergence.found) {
      std::cout << "replay: FAILED after " << r.outputs_checked << " matching outputs — "
                << formatDivergence(r.divergence, "recorded", "replayed") << "\n";
      return kExitDiffers;
    }
    std::cout << "replay: OK — " << r.outputs_checked << " stack outputs from " << r.tasks_run
              << " task runs reproduced bit for bit (hash " << r.hash << (record.empty() ? "" : ", log " + record) << ")\n";
    return kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "terrace replay: " << e.what() << "\n";
    return kExitBadInput;
  }
}

int checkCommand(const std::string& path, const std::string& requirements, bool json) {
  std::vector<Requirement> reqs;
  try {
    reqs = loadRequirements(requirements);
  } catch (const std::exception& e) {
    std::cerr << "terrace check: " << e.what() << "\n";
    return kExitBadInput;
  }
  const auto log = openLog("check", path);
  if (!log) return kExitBadLog;
  if (reportProblem("check", *log)) return kExitBadLog;
  std::vector<RequirementResult> results;
  try {
    results = checkRequirements(*log, reqs);
  } catch (const std::exception& e) {
    std::cerr << "terrace check: " << e.what() << "\n";
    return kExitBadLog;
  }
  int failed = 0, passed = 0;
  for (const RequirementResult& r : results) {
    failed += r.verdict == Verdict::kFail;
    passed += r.verdict == Verdict::kPass;
    if (json) continue;
    std::cout << r.id << "  " << verdictName(r.verdict) << "  " << r.detail;
    if (r.has_robustness) {
      char margin[64];
      std::snprintf(margin, sizeof margin, "%+.4g", r.robustness);
      std::cout << "  [robustness " << margin << " " << r.unit << ", " << r.clause << "]";
    }
    std::cout << "\n";
  }
  if (json) {
    std::cout << requirementsJson(results) << "\n";
    return failed ? kExitDiffers : kExitOk;
  }
  std::cout << "check: " << passed << " passed, " << failed << " failed, " << results.size() - passed - failed
            << " not exercised (" << requirements << ")\n";
  return failed ? kExitDiffers : kExitOk;
}

}  // namespace terrace
