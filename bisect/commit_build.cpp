#include "bisect/commit_build.hpp"

#include <xxhash.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace terrace {
namespace fs = std::filesystem;
namespace {

std::string tailOf(const std::string& path, std::size_t lines) {
  std::ifstream in(path);
  std::vector<std::string> all;
  for (std::string l; std::getline(in, l);) all.push_back(l);
  std::string out;
  for (std::size_t i = all.size() > lines ? all.size() - lines : 0; i < all.size(); ++i) out += all[i] + "\n";
  return out;
}

std::string hex16(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

ChildResult git(const std::string& top, std::vector<std::string> args) {
  args.insert(args.begin(), {"git", "-C", top});
  RunChildOptions o;
  o.timeout_s = 300;
  const ChildResult r = runChild(args, o);
  if (r.interrupted) throw BuildError("interrupted");
  return r;
}

std::string gitMust(const std::string& top, const std::vector<std::string>& args, const std::string& what) {
  const ChildResult r = git(top, args);
  if (r.code != 0) throw BuildError(what + ": " + trimmed(r.out));
  return trimmed(r.out);
}

std::string repositoryTop(const std::string& path) {
  const ChildResult t = git(path, {"rev-parse", "--show-toplevel"});
  if (t.code != 0) throw BuildError(path + " is not inside a git repository: " + trimmed(t.out), 2);
  return trimmed(t.out);
}

std::string defaultWorkDir(const std::string& top, const std::string& kind) {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  const fs::path base = xdg && *xdg ? fs::path(xdg) : fs::path(home && *home ? home : "/tmp") / ".cache";
  const std::string h = hex16(XXH3_64bits(top.data(), top.size())).substr(0, 8);
  return (base / "terrace" / kind / (fs::path(top).filename().string() + "-" + h)).string();
}

CommitBuilds::CommitBuilds(CommitBuildOptions o) : o_(std::move(o)) {
  for (const char* d : {"bin", "logs", "wt"}) fs::create_directories(fs::path(o_.work) / d);
  git(o_.top, {"worktree", "prune"});  // what an earlier killed run left registered
}

CommitBuilds::Worktree::Worktree(const CommitBuilds& owner, std::string path) : owner_(owner), path_(std::move(path)) {}

CommitBuilds::Worktree::~Worktree() {
  try {
    RunChildOptions o;
    o.timeout_s = 120;
    runChild({"git", "-C", owner_.top(), "worktree", "remove", "--force", path_}, o);
  } catch (const std::exception&) {
  }
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::unique_ptr<CommitBuilds::Worktree> CommitBuilds::checkout(const std::string& commit) const {
  const fs::path wt = fs::path(o_.work) / "wt" / commit.substr(0, 12);
  git(o_.top, {"worktree", "remove", "--force", wt.string()});
  std::error_code ec;
  fs::remove_all(wt, ec);
  gitMust(o_.top, {"worktree", "add", "--detach", "--force", wt.string(), commit}, "git worktree add " + commit);
  return std::make_unique<Worktree>(*this, wt.string());
}

// The build inputs of a commit: its tree without what the terrace binary does
// not depend on. Two commits with the same key build the same binary.
std::string CommitBuilds::buildKey(const std::string& commit) const {
  std::istringstream in(gitMust(o_.top, {"ls-tree", "-r", "--full-tree", commit}, "git ls-tree " + commit));
  XXH3_state_t* st = XXH3_createState();
  XXH3_64bits_reset(st);
  for (std::string line; std::getline(in, line);) {
    const std::size_t tab = line.find('\t');
    const std::string path = tab == std::string::npos ? line : line.substr(tab + 1);
    const bool unused = path.rfind("scenarios/", 0) == 0 || path.rfind("golden/", 0) == 0 || path.rfind("docs/", 0) == 0 ||
                        path.rfind("tests/", 0) == 0 || path.rfind("bench/", 0) == 0 ||
                        (path.size() > 3 && path.compare(path.size() - 3, 3, ".md") == 0);
    if (!unused) XXH3_64bits_update(st, line.data(), line.size());
  }
  const std::uint64_t key = XXH3_64bits_digest(st);
  XXH3_freeState(st);
  return hex16(key);
}

std::string CommitBuilds::binary(const std::string& commit, const Worktree& wt, std::string* why) {
  const fs::path bin_dir = fs::path(o_.work) / "bin" / buildKey(commit);
  const fs::path bin = bin_dir / "terrace";
  if (fs::exists(bin)) {
    say("reusing the binary of the same build inputs for " + commit.substr(0, 12));
    return bin.string();
  }
  const std::string log = (fs::path(o_.work) / "logs" / (commit.substr(0, 12) + ".build.txt")).string();
  std::remove(log.c_str());
  say("building " + commit.substr(0, 12) + " in " + wt.path());
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path build = fs::path(wt.path()) / "build" / "release";  // the depth of the user's build/release: ccache hits
  RunChildOptions ro;
  ro.output = log;
  ro.timeout_s = o_.build_timeout_s;
  ChildResult c = runChild({"cmake", "-S", wt.path(), "-B", build.string(), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release"}, ro);
  const double left = o_.build_timeout_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (c.code == 0) {
    ro.timeout_s = std::max(1.0, left);
    c = runChild({"cmake", "--build", build.string(), "-j", std::to_string(o_.jobs), "--target", "terrace"}, ro);
  }
  ++builds_;
  if (c.interrupted) throw BuildError("interrupted while building " + commit.substr(0, 12));
  if (c.code != 0) {
    *why = "does not build (" + c.describe() + ", " + log + "): " + trimmed(tailOf(log, 3));
    return "";
  }
  fs::create_directories(bin_dir);
  std::error_code ec;
  fs::copy_file(build / "terrace", bin.string() + ".tmp", fs::copy_options::overwrite_existing, ec);
  // Commits before the PNG writer moved into the binary keep it beside it, as a module.
  if (!ec && fs::exists(build / "terrace_png.so"))
    fs::copy_file(build / "terrace_png.so", bin_dir / "terrace_png.so", fs::copy_options::overwrite_existing, ec);
  if (!ec) fs::rename(bin.string() + ".tmp", bin, ec);  // a binary appears whole or not at all
  if (ec) {
    *why = "cannot keep its binary: " + ec.message();
    return "";
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "  built in %.0f s",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  say(buf);
  return bin.string();
}

}  // namespace terrace
