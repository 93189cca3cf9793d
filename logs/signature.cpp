#include "logs/signature.hpp"

#include <sodium.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

namespace terrace {
namespace fs = std::filesystem;
namespace {

constexpr const char* kSignatureRecord = "terrace.signature";
constexpr const char* kSecretHeader = "terrace ed25519 secret key 1";
constexpr const char* kPublicHeader = "terrace ed25519 public key 1";

void initSodium() {
  if (sodium_init() < 0) throw SignatureError("libsodium could not be initialised");
}

std::string toHex(const unsigned char* p, std::size_t n) {
  std::string out(2 * n, '0');
  sodium_bin2hex(out.data(), out.size() + 1, p, n);
  return out;
}

template <std::size_t N>
bool fromHex(const std::string& hex, std::array<unsigned char, N>& out) {
  std::size_t len = 0;
  return hex.size() == 2 * N && sodium_hex2bin(out.data(), N, hex.data(), hex.size(), nullptr, &len, nullptr) == 0 && len == N;
}

std::string blake2b(const std::string& text) {
  unsigned char h[32];
  crypto_generichash(h, sizeof h, reinterpret_cast<const unsigned char*>(text.data()), text.size(), nullptr, 0);
  return toHex(h, sizeof h);
}

// "k=v\n" in key order: the same digest whatever order a writer listed the entries in.
std::string canonical(const KeyValues* kv) {
  std::map<std::string, std::string> sorted;
  if (kv) sorted.insert(kv->begin(), kv->end());
  std::string out;
  for (const auto& [k, v] : sorted) out += k + '=' + v + '\n';
  return out;
}

// What the signature covers, part by part: (name, BLAKE2b-256 of its canonical text).
std::vector<std::pair<std::string, std::string>> signedParts(const LogFile& log) {
  std::string chain = "hash=" + log.hash() + "\n";
  for (const char* k : {"message_count", "end_ns"}) chain += std::string(k) + "=" + log.metadataValue("terrace.result", k) + "\n";
  std::string attachments;
  for (const char* name : {"scenario.yaml", "robot.urdf"})
    if (const std::string* a = log.attachment(name)) attachments += std::string(name) + "=" + blake2b(*a) + "\n";
  return {{"chain", blake2b(chain)},
          {"fingerprint", blake2b(canonical(log.metadata("terrace.fingerprint")))},
          {"run", blake2b(canonical(log.metadata("terrace.run")))},
          {"result", blake2b(canonical(log.metadata("terrace.result")))},
          {"attachments", blake2b(attachments)}};
}

std::string partsText(const std::vector<std::pair<std::string, std::string>>& parts) {
  std::string out;
  for (const auto& [k, v] : parts) out += (out.empty() ? "" : ";") + k + "=" + v;
  return out;
}

// The bytes signed: a domain label, then the parts.
std::string message(const std::string& parts) { return std::string("terrace signature 1\n") + parts + "\n"; }

std::map<std::string, std::string> readKeyFile(const std::string& path, const char* header) {
  std::ifstream in(path);
  if (!in) throw SignatureError(path + ": cannot open key file");
  std::map<std::string, std::string> out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (n == 1) {
      if (line != header) throw SignatureError(path + ":1: not a terrace key file (expected '" + header + "')");
      continue;
    }
    if (line.empty()) continue;
    const std::size_t colon = line.find(": ");
    if (colon == std::string::npos) throw SignatureError(path + ":" + std::to_string(n) + ": expected 'key: value'");
    out[line.substr(0, colon)] = line.substr(colon + 2);
  }
  if (n == 0) throw SignatureError(path + ": empty key file");
  return out;
}

}  // namespace

std::string SigningKey::id() const { return "ed25519:" + toHex(public_key.data(), public_key.size()).substr(0, 16); }

SigningKey generateKey(const std::string& name) {
  initSodium();
  SigningKey k;
  k.name = name;
  crypto_sign_keypair(k.public_key.data(), k.secret_key.data());
  return k;
}

void saveKey(const SigningKey& key, const std::string& path) {
  for (const std::string& p : {path, path + ".pub"})
    if (fs::exists(p)) throw SignatureError(p + ": exists; not overwriting a key");
  const std::string pub = toHex(key.public_key.data(), key.public_key.size());
  {
    const mode_t old = umask(077);  // the secret key is born private
    std::ofstream out(path);
    umask(old);
    if (!out) throw SignatureError(path + ": cannot write");
    out << kSecretHeader << "\nname: " << key.name << "\npublic: " << pub
        << "\nsecret: " << toHex(key.secret_key.data(), key.secret_key.size()) << "\n";
    if (!out) throw SignatureError(path + ": write failed");
  }
  std::ofstream out(path + ".pub");
  out << kPublicHeader << "\nname: " << key.name << "\npublic: " << pub << "\n";
  if (!out) throw SignatureError(path + ".pub: write failed");
}

SigningKey loadKey(const std::string& path) {
  initSodium();
  const auto kv = readKeyFile(path, kSecretHeader);
  SigningKey k;
  for (const char* field : {"name", "public", "secret"})
    if (!kv.count(field)) throw SignatureError(path + ": no '" + field + ":' line");
  k.name = kv.at("name");
  if (!fromHex(kv.at("public"), k.public_key)) throw SignatureError(path + ": public: expected 64 hex digits");
  if (!fromHex(kv.at("secret"), k.secret_key)) throw SignatureError(path + ": secret: expected 128 hex digits");
  // The secret key holds its public half: a file whose two halves disagree is damaged.
  std::array<unsigned char, 32> derived{};
  crypto_sign_ed25519_sk_to_pk(derived.data(), k.secret_key.data());
  if (derived != k.public_key) throw SignatureError(path + ": public does not belong to secret (damaged key file)");
  return k;
}

SignatureCheck checkSignature(const LogFile& log) {
  SignatureCheck c;
  const KeyValues* rec = log.metadata(kSignatureRecord);
  if (!rec) {
    c.what = "not signed";
    return c;
  }
  initSodium();
  c.present = true;
  c.signer = log.metadataValue(kSignatureRecord, "signer");
  c.public_key = log.metadataValue(kSignatureRecord, "public_key");
  std::array<unsigned char, 32> pk{};
  std::array<unsigned char, crypto_sign_BYTES> sig{};
  if (log.metadataValue(kSignatureRecord, "algorithm") != "ed25519" || !fromHex(c.public_key, pk) ||
      !fromHex(log.metadataValue(kSignatureRecord, "signature"), sig)) {
    c.what = "the signature record is malformed";
    return c;
  }
  c.key_id = "ed25519:" + c.public_key.substr(0, 16);
  // Which part changed, by the digests the signer recorded; then the signature over them.
  const std::string recorded = log.metadataValue(kSignatureRecord, "parts");
  const auto mine = signedParts(log);
  for (const auto& [name, digest] : mine)
    if (recorded.find(name + "=" + digest) == std::string::npos) {
      c.what = "the log's " + name + " changed after it was signed";
      return c;
    }
  if (recorded != partsText(mine)) {
    c.what = "the signature record's parts are not the ones this terrace signs";
    return c;
  }
  const std::string m = message(recorded);
  if (crypto_sign_verify_detached(sig.data(), reinterpret_cast<const unsigned char*>(m.data()), m.size(), pk.data()) != 0) {
    c.what = "the signature does not hold over its parts (forged or damaged)";
    return c;
  }
  c.valid = true;
  c.what = "holds";
  return c;
}

void signLog(const std::string& in, const std::string& out, const SigningKey& key) {
  initSodium();
  const auto log = LogFile::load(in, false);
  if (!log->complete()) throw SignatureError("cannot sign " + log->problem().describe(in));
  const std::string parts = partsText(signedParts(*log));
  const std::string m = message(parts);
  std::array<unsigned char, crypto_sign_BYTES> sig{};
  crypto_sign_detached(sig.data(), nullptr, reinterpret_cast<const unsigned char*>(m.data()), m.size(), key.secret_key.data());

  // The same records in the same order, then the signature (an earlier one is replaced).
  mcap::Reader reader(in);
  mcap::WriterOptions wo;
  wo.profile = reader.profile();
  wo.library = reader.library();
  mcap::Writer writer;
  const std::string tmp = out + ".tmp";
  writer.open(tmp, wo);
  std::set<std::uint16_t> schemas, channels;
  mcap::Reader::Visitor v;
  v.schema = [&](const mcap::Schema& s) {
    if (schemas.insert(s.id).second) writer.addSchema(s);
  };
  v.channel = [&](const mcap::Channel& c) {
    if (channels.insert(c.id).second) writer.addChannel(c);
  };
  v.message = [&](const mcap::Message& msg) { writer.write(msg); };
  v.metadata = [&](const mcap::MetadataRecord& r) {
    if (r.name != kSignatureRecord) writer.writeMetadata(r);
  };
  v.attachment = [&](const mcap::Attachment& a) { writer.writeAttachment(a); };
  if (const mcap::ReadError e = reader.scan(v); !e.ok()) {
    std::remove(tmp.c_str());
    throw SignatureError("cannot sign " + in + ": " + e.toString());
  }
  for (const auto& [id, s] : reader.summary().schemas) v.schema(s);
  for (const auto& [id, c] : reader.summary().channels) v.channel(c);  // digest-only channels are only there
  writer.writeMetadata({kSignatureRecord,
                        {{"algorithm", "ed25519"},
                         {"signer", key.name},
                         {"public_key", toHex(key.public_key.data(), key.public_key.size())},
                         {"parts", parts},
                         {"signature", toHex(sig.data(), sig.size())}}});
  writer.close();
  if (std::rename(tmp.c_str(), out.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw SignatureError("cannot move " + tmp + " to " + out);
  }
}

}  // namespace terrace
