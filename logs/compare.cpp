#include "logs/compare.hpp"

#include <google/protobuf/reflection.h>
#include <google/protobuf/text_format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <sstream>

namespace terrace {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::Reflection;

std::string num(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

bool sameDouble(double x, double y, double tol) {
  if (tol == 0.0) return std::memcmp(&x, &y, sizeof x) == 0;
  if (std::isnan(x) || std::isnan(y)) return std::isnan(x) && std::isnan(y);
  return std::fabs(x - y) <= tol;
}

// Compares one (possibly repeated) field element; fills values on difference.
// fa and fb are the same field in each message's own descriptor pool (two logs
// may carry their schemas separately).
bool sameElement(const Message& a, const FieldDescriptor* fa, const Message& b, const FieldDescriptor* fb, int i, double tol,
                 std::string& path, std::string& va, std::string& vb) {
  const Reflection* ra = a.GetReflection();
  const Reflection* rb = b.GetReflection();
  const bool rep = fa->is_repeated();
  const FieldDescriptor* f = fa;
  switch (f->cpp_type()) {
    case FieldDescriptor::CPPTYPE_DOUBLE: {
      const double x = rep ? ra->GetRepeatedDouble(a, f, i) : ra->GetDouble(a, f);
      const double y = rep ? rb->GetRepeatedDouble(b, fb, i) : rb->GetDouble(b, fb);
      if (sameDouble(x, y, tol)) return true;
      va = num(x), vb = num(y);
      return false;
    }
    case FieldDescriptor::CPPTYPE_FLOAT: {
      const double x = rep ? ra->GetRepeatedFloat(a, f, i) : ra->GetFloat(a, f);
      const double y = rep ? rb->GetRepeatedFloat(b, fb, i) : rb->GetFloat(b, fb);
      if (sameDouble(x, y, tol)) return true;
      va = num(x), vb = num(y);
      return false;
    }
    case FieldDescriptor::CPPTYPE_MESSAGE: {
      const Message& x = rep ? ra->GetRepeatedMessage(a, f, i) : ra->GetMessage(a, f);
      const Message& y = rep ? rb->GetRepeatedMessage(b, fb, i) : rb->GetMessage(b, fb);
      std::string sub;
      if (!firstFieldDifference(x, y, tol, sub, va, vb)) return true;
      path += "." + sub;
      return false;
    }
    case FieldDescriptor::CPPTYPE_STRING: {
      // Strings and bytes: exact; long ones (images, grids) summarized at their first differing byte.
      std::string scratch_a, scratch_b;
      const std::string& x = rep ? ra->GetRepeatedStringReference(a, f, i, &scratch_a) : ra->GetStringReference(a, f, &scratch_a);
      const std::string& y = rep ? rb->GetRepeatedStringReference(b, fb, i, &scratch_b) : rb->GetStringReference(b, fb, &scratch_b);
      if (x == y) return true;
      if (x.size() <= 64 && y.size() <= 64 && f->type() == FieldDescriptor::TYPE_STRING) {
        va = "\"" + x + "\"", vb = "\"" + y + "\"";
        return false;
      }
      std::size_t at = 0;
      while (at < x.size() && at < y.size() && x[at] == y[at]) ++at;
      const auto show = [at](const std::string& v) {
        char buf[96];
        if (at < v.size())
          std::snprintf(buf, sizeof buf, "%zu bytes, byte %zu = 0x%02x", v.size(), at, static_cast<unsigned char>(v[at]));
        else
          std::snprintf(buf, sizeof buf, "%zu bytes (ends at byte %zu)", v.size(), at);
        return std::string(buf);
      };
      va = show(x), vb = show(y);
      return false;
    }
    default: {
      // Integers, bools, enums: exact, compared through their text form.
      std::string x, y;
      google::protobuf::TextFormat::Printer p;
      p.SetSingleLineMode(true);
      p.PrintFieldValueToString(a, f, rep ? i : -1, &x);
      p.PrintFieldValueToString(b, fb, rep ? i : -1, &y);
      if (x == y) return true;
      va = x, vb = y;
      return false;
    }
  }
}

const LogChannel* channelOf(const LogFile& log, const LogMessage& m) { return log.channel(m.channel); }
std::string topicOf(const LogFile& log, const LogMessage& m) {
  const LogChannel* c = channelOf(log, m);
  return c ? c->topic : "channel " + std::to_string(m.channel);
}

}  // namespace

double Tolerances::forTopic(const std::string& topic) const {
  const auto it = per_channel.find(topic);
  return it == per_channel.end() ? default_abs : it->second;
}

bool firstFieldDifference(const Message& a, const Message& b, double tol, std::string& path, std::string& va, std::string& vb) {
  const auto* d = a.GetDescriptor();
  if (d->full_name() != b.GetDescriptor()->full_name()) {
    path = "(type)";
    va = d->full_name(), vb = b.GetDescriptor()->full_name();
    return true;
  }
  for (int k = 0; k < d->field_count(); ++k) {
    const FieldDescriptor* fa = d->field(k);
    const FieldDescriptor* fb = b.GetDescriptor()->FindFieldByNumber(fa->number());
    if (!fb) continue;
    if (fa->is_repeated()) {
      const int na = a.GetReflection()->FieldSize(a, fa), nb = b.GetReflection()->FieldSize(b, fb);
      const int n = std::min(na, nb);
      for (int i = 0; i < n; ++i) {
        path = fa->name() + "[" + std::to_string(i) + "]";
        if (!sameElement(a, fa, b, fb, i, tol, path, va, vb)) return true;
      }
      if (na != nb) {
        path = fa->name() + ".size";
        va = std::to_string(na), vb = std::to_string(nb);
        return true;
      }
    } else {
      path = fa->name();
      if (!sameElement(a, fa, b, fb, 0, tol, path, va, vb)) return true;
    }
  }
  path.clear();
  return false;
}

Divergence compareMessages(const LogFile& log_a, const LogMessage& a, const LogFile& log_b, const LogMessage& b, double tol) {
  Divergence d;
  d.log_time = a.log_time;
  d.channel = topicOf(log_a, a);
  const std::string tb = topicOf(log_b, b);
  if (d.channel != tb || a.log_time != b.log_time) {
    d.found = true;
    d.log_time = std::min(a.log_time, b.log_time);
    d.field = "(message)";
    d.a = d.channel + " at " + std::to_string(a.log_time) + " ns";
    d.b = tb + " at " + std::to_string(b.log_time) + " ns";
    d.what = "the message sequence differs";
    return d;
  }
  if (a.data == b.data && a.publish_time == b.publish_time) return d;
  if (a.publish_time != b.publish_time) {
    d.found = true;
    d.field = "(publish_time)";
    d.a = std::to_string(a.publish_time), d.b = std::to_string(b.publish_time);
    d.what = "the message was published at a different time";
    return d;
  }
  const auto ma = log_a.decode(a), mb = log_b.decode(b);
  if (!ma || !mb) {
    d.found = a.data != b.data;
    d.field = "(bytes)";
    d.a = std::to_string(a.data.size()) + " bytes", d.b = std::to_string(b.data.size()) + " bytes";
    d.what = "payloads differ and cannot be decoded";
    return d;
  }
  std::string path, va, vb;
  if (firstFieldDifference(*ma, *mb, tol, path, va, vb)) {
    d.found = true;
    d.field = path, d.a = va, d.b = vb;
    d.what = tol == 0.0 ? "values differ" : "values differ by more than the tolerance " + num(tol);
  } else if (tol == 0.0) {
    // Same fields, different bytes (e.g. unknown fields): still not bit-identical.
    d.found = true;
    d.field = "(bytes)";
    d.a = std::to_string(a.data.size()) + " bytes", d.b = std::to_string(b.data.size()) + " bytes";
    d.what = "encodings differ";
  }
  return d;
}

namespace {

// The first checkpoint window (from `k`) in which a digest-only channel of
// either log differs between the two: count and digest.
Divergence firstDigestDifference(const LogFile& a, const LogFile& b, std::size_t k, const std::vector<std::string>& topics) {
  Divergence d;
  const auto& ca = a.checkpoints();
  const auto& cb = b.checkpoints();
  for (; k < ca.size() && k < cb.size(); ++k) {
    const auto da = a.windowDigests(k, topics), db = b.windowDigests(k, topics);
    if (da == db) continue;
    // In channel order (declaration order: sensors before what is computed from them).
    std::vector<std::string> ordered = topics;
    const auto id = [&](const std::string& t) {
      const LogChannel* c = a.channelByTopic(t);
      return c ? c->id : std::uint16_t{0xFFFF};
    };
    std::sort(ordered.begin(), ordered.end(), [&](const std::string& x, const std::string& y) { return id(x) < id(y); });
    for (const auto& t : ordered) {
      const auto ia = da.find(t), ib = db.find(t);
      const WindowDigest wa = ia == da.end() ? WindowDigest{} : ia->second, wb = ib == db.end() ? WindowDigest{} : ib->second;
      if (wa == wb) continue;
      const auto text = [](const WindowDigest& w) {
        char buf[48];
        std::snprintf(buf, sizeof buf, "%u messages, digest %016llx", w.count, static_cast<unsigned long long>(w.digest));
        return std::string(buf);
      };
      d.found = true;
      d.log_time = k == 0 ? a.startTime() : ca[k - 1].end;
      d.channel = t;
      d.field = "(window digest)";
      d.a = text(wa), d.b = text(wb);
      d.what = "its messages differ in the window up to t=" + secondsText(ca[k].end) +
               " s (a digest-only channel: the thinned log keeps its digests, not its bytes)";
      return d;
    }
  }
  return d;
}

}  // namespace

Divergence compareLogs(const LogFile& a, const LogFile& b, bool exact, const Tolerances& tol) {
  // A thinned log holds some channels as window digests: their content is
  // compared by digest (bit for bit) or not at all (within tolerances).
  std::vector<std::string> digest_only = a.digestOnlyTopics();
  for (const auto& t : b.digestOnlyTopics())
    if (!a.digestOnly(t)) digest_only.push_back(t);
  const auto skipped = [&](const LogFile& log, const LogMessage& m) {
    if (m.channel == kHashChannelId) return true;
    if (digest_only.empty()) return false;
    const LogChannel* c = channelOf(log, m);
    return c && std::find(digest_only.begin(), digest_only.end(), c->topic) != digest_only.end();
  };
  std::size_t ia = 0, ib = 0, k = 0;
  if (exact) {
    // Skip every window whose checkpoint agrees.
    const auto& ca = a.checkpoints();
    const auto& cb = b.checkpoints();
    while (k < ca.size() && k < cb.size() && ca[k].end == cb[k].end && ca[k].chain == cb[k].chain &&
           ca[k].message_count == cb[k].message_count)
      ++k;
    if (k > 0) {
      ia = ca[k - 1].message_index;
      ib = cb[k - 1].message_index;
    }
  }
  Divergence by_digest;
  if (exact && !digest_only.empty()) by_digest = firstDigestDifference(a, b, k, digest_only);
  // A digest difference names its window only: a kept channel's difference in
  // that window (or before) is the more precise answer.
  const auto earliest = [&](const Divergence& content) {
    if (!by_digest.found) return content;
    const Time window_end = by_digest.log_time + a.checkpointPeriod();
    return content.found && content.log_time < window_end ? content : by_digest;
  };
  const auto& ma = a.messages();
  const auto& mb = b.messages();
  while (true) {
    while (ia < ma.size() && skipped(a, ma[ia])) ++ia;
    while (ib < mb.size() && skipped(b, mb[ib])) ++ib;
    if (ia == ma.size() || ib == mb.size()) break;
    const double t = exact ? 0.0 : tol.forTopic(topicOf(a, ma[ia]));
    Divergence d = compareMessages(a, ma[ia], b, mb[ib], t);
    if (d.found) return earliest(d);
    if (by_digest.found && ma[ia].log_time >= by_digest.log_time + a.checkpointPeriod()) return by_digest;
    ++ia, ++ib;
  }
  Divergence d;
  if (ia < ma.size() || ib < mb.size()) {
    d.found = true;
    const bool a_longer = ia < ma.size();
    const LogMessage& m = a_longer ? ma[ia] : mb[ib];
    d.log_time = m.log_time;
    d.channel = topicOf(a_longer ? a : b, m);
    d.field = "(message)";
    d.a = a_longer ? "present" : "log ends";
    d.b = a_longer ? "log ends" : "present";
    d.what = std::string(a_longer ? "the first" : "the second") + " log has more messages";
    return earliest(d);
  }
  if (by_digest.found) return by_digest;
  if (exact && a.hash() != b.hash()) {
    d.found = true;
    d.log_time = std::max(a.endTime(), b.endTime());
    d.channel = kHashTopic;
    d.field = "hash";
    d.a = a.hash(), d.b = b.hash();
    d.what = "every message matches but the final hashes differ";
  }
  return d;
}

double maxFloatDifference(const Message& a, const Message& b) {
  const auto* d = a.GetDescriptor();
  const Reflection* ra = a.GetReflection();
  const Reflection* rb = b.GetReflection();
  double worst = 0.0;
  const auto take = [&](double x, double y) {
    if (std::isnan(x) || std::isnan(y)) {
      if (std::isnan(x) != std::isnan(y)) worst = INFINITY;
      return;
    }
    worst = std::max(worst, std::fabs(x - y));
  };
  for (int k = 0; k < d->field_count(); ++k) {
    const FieldDescriptor* fa = d->field(k);
    const FieldDescriptor* fb = b.GetDescriptor()->FindFieldByNumber(fa->number());
    if (!fb || fb->cpp_type() != fa->cpp_type()) continue;
    const bool rep = fa->is_repeated();
    const int n = rep ? std::min(ra->FieldSize(a, fa), rb->FieldSize(b, fb)) : 1;
    for (int i = 0; i < n; ++i) {
      switch (fa->cpp_type()) {
        case FieldDescriptor::CPPTYPE_DOUBLE:
          take(rep ? ra->GetRepeatedDouble(a, fa, i) : ra->GetDouble(a, fa), rep ? rb->GetRepeatedDouble(b, fb, i) : rb->GetDouble(b, fb));
          break;
        case FieldDescriptor::CPPTYPE_FLOAT:
          take(rep ? ra->GetRepeatedFloat(a, fa, i) : ra->GetFloat(a, fa), rep ? rb->GetRepeatedFloat(b, fb, i) : rb->GetFloat(b, fb));
          break;
        case FieldDescriptor::CPPTYPE_MESSAGE:
          worst = std::max(worst, maxFloatDifference(rep ? ra->GetRepeatedMessage(a, fa, i) : ra->GetMessage(a, fa),
                                                     rep ? rb->GetRepeatedMessage(b, fb, i) : rb->GetMessage(b, fb)));
          break;
        default: break;
      }
    }
  }
  return worst;
}

std::vector<ChannelDivergence> channelDivergences(const LogFile& a, const LogFile& b, const Tolerances& tol) {
  // Each topic's messages, in order, in both logs.
  std::map<std::string, std::pair<std::vector<const LogMessage*>, std::vector<const LogMessage*>>> by_topic;
  std::vector<std::string> order;
  const auto collect = [&](const LogFile& log, bool first) {
    for (const LogMessage& m : log.messages()) {
      if (m.channel == kHashChannelId) continue;
      const std::string t = topicOf(log, m);
      auto [it, fresh] = by_topic.try_emplace(t);
      if (fresh) order.push_back(t);
      (first ? it->second.first : it->second.second).push_back(&m);
    }
  };
  collect(a, true);
  collect(b, false);
  std::vector<ChannelDivergence> out;
  for (const std::string& t : order) {
    const auto& [ma, mb] = by_topic[t];
    ChannelDivergence c;
    c.topic = t;
    c.count_a = a.digestOnly(t) ? a.digestedCount(t) : ma.size();
    c.count_b = b.digestOnly(t) ? b.digestedCount(t) : mb.size();
    c.tolerance = tol.forTopic(t);
    c.digest_only = a.digestOnly(t) || b.digestOnly(t);
    const std::size_t n = std::min(ma.size(), mb.size());
    for (std::size_t i = 0; i < n && !c.digest_only; ++i) {
      const LogMessage& x = *ma[i];
      const LogMessage& y = *mb[i];
      if (x.data == y.data && x.log_time == y.log_time && x.publish_time == y.publish_time) continue;
      ++c.differing;
      if (c.first < 0) c.first = std::min(x.log_time, y.log_time);
      double err = 0.0;
      const auto px = a.decode(x), py = b.decode(y);
      if (px && py) err = maxFloatDifference(*px, *py);
      if (err > c.max_error) c.max_error = err, c.max_at = x.log_time;
      if (err > c.tolerance) {
        ++c.over;
        if (c.first_over < 0) c.first_over = x.log_time;
      }
    }
    if (ma.size() != mb.size() && c.first < 0 && !c.digest_only)
      c.first = n < ma.size() ? ma[n]->log_time : mb[n]->log_time;
    if (c.digest_only && c.count_a != c.count_b) c.first = 0;
    if (c.differing || c.count_a != c.count_b) out.push_back(c);
  }
  return out;
}

std::string formatDivergence(const Divergence& d, const std::string& name_a, const std::string& name_b) {
  std::ostringstream os;
  os << "first divergence at t=" << d.log_time << " ns (" << secondsText(d.log_time) << " s), channel " << d.channel
     << ", field " << d.field << ": " << name_a << "=" << d.a << " " << name_b << "=" << d.b << " (" << d.what << ")";
  return os.str();
}

}  // namespace terrace
