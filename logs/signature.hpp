#pragma once
// Signed evidence: an Ed25519 signature (libsodium) over what a log certifies —
// its hash chain's end (hash, message count, end time, recomputed on every
// read), its build fingerprint, its run and result metadata (the case, the
// verdict) and its attachments (the scenario and the robot it ran). The
// signature is Metadata `terrace.signature`, outside the chain, with the
// signer's name and public key and a BLAKE2b digest of each part, so a check
// says which part changed after signing. XXH3 finds damage; the signature
// finds a forger, who would have to recompute every digest and cannot sign.
#include <array>
#include <stdexcept>
#include <string>

#include "logs/log_file.hpp"

namespace terrace {

struct SignatureError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct SigningKey {
  std::string name;  // who signs, e.g. "Ada Lovelace <ada@example.org>"
  std::array<unsigned char, 32> public_key{};
  std::array<unsigned char, 64> secret_key{};
  std::string id() const;  // "ed25519:" + the public key's first 16 hex digits
};

SigningKey generateKey(const std::string& name);
// PATH (the secret key, mode 0600) and PATH.pub (the public one); refuses to overwrite.
void saveKey(const SigningKey& key, const std::string& path);
// Throws SignatureError naming the file, the line and what is wrong.
SigningKey loadKey(const std::string& path);

struct SignatureCheck {
  bool present = false;  // the log carries a signature
  bool valid = false;    // it holds over the log as it is
  std::string signer, key_id, public_key;
  std::string what;      // why it does not hold (the part that changed), or "holds"
};
SignatureCheck checkSignature(const LogFile& log);

// Writes `in` again as `out` (the same records, in order) with the signature
// appended; `in` must be complete and its chain recompute (else SignatureError).
// in == out replaces the file atomically.
void signLog(const std::string& in, const std::string& out, const SigningKey& key);

}  // namespace terrace
