// terrace keygen · sign: Ed25519 keys and signed logs (logs/signature.hpp).
#include <iostream>

#include "cli/commands.hpp"
#include "logs/signature.hpp"

namespace terrace {

int keygenCommand(const std::string& path, const std::string& name) {
  try {
    const SigningKey k = generateKey(name);
    saveKey(k, path);
    std::cout << "keygen: " << path << " (secret, mode 0600) and " << path << ".pub; key " << k.id() << ", signer '" << name << "'\n";
    return kExitOk;
  } catch (const SignatureError& e) {
    std::cerr << "terrace keygen: " << e.what() << "\n";
    return kExitBadInput;
  }
}

int signCommand(const std::string& log, const std::string& key_path, const std::string& output) {
  SigningKey key;
  try {
    key = loadKey(key_path);
  } catch (const SignatureError& e) {
    std::cerr << "terrace sign: " << e.what() << "\n";
    return kExitBadInput;
  }
  const std::string out = output.empty() ? log : output;
  try {
    signLog(log, out, key);
  } catch (const SignatureError& e) {
    std::cerr << "terrace sign: " << e.what() << "\n";
    return kExitBadLog;
  } catch (const mcap::Error& e) {
    std::cerr << "terrace sign: " << e.what() << "\n";
    return kExitBadLog;
  }
  std::cout << "sign: " << out << " signed by '" << key.name << "' (" << key.id() << ")\n";
  return kExitOk;
}

std::string signatureLine(const LogFile& log) {
  const SignatureCheck s = checkSignature(log);
  if (!s.present) return "not signed";
  return (s.valid ? "signed by '" : "signature of '") + s.signer + "' (" + s.key_id + "): " + s.what;
}

}  // namespace terrace
