#include "replay/snapshot.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "engine/core/archive.hpp"

namespace terrace {
namespace {

constexpr char kMagic[] = "TERRACE-SNAPSHOT\n";

SnapshotHeader readHeader(ArchiveReader& in, const std::string& path) {
  if (in.str() != kMagic) throw SnapshotError(path + ": not a terrace snapshot");
  const std::uint32_t version = in.u32();
  if (version != kSnapshotFormatVersion)
    throw SnapshotError(path + ": snapshot format " + std::to_string(version) + " is not supported (this build reads " +
                        std::to_string(kSnapshotFormatVersion) + ")");
  SnapshotHeader h;
  in(h);
  return h;
}

}  // namespace

void writeSnapshot(const std::string& path, const SnapshotHeader& h, const Simulation& sim, Recorder& recorder) {
  ArchiveWriter out;
  out.str(kMagic);
  out.u32(kSnapshotFormatVersion);
  out(h);
  out(sim);
  recorder.save(out);
  out.tag("end");

  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw SnapshotError(path + ": cannot write snapshot");
    f.write(out.bytes().data(), static_cast<std::streamsize>(out.bytes().size()));
    if (!f) throw SnapshotError(path + ": write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw SnapshotError(path + ": cannot move snapshot into place");
}

SnapshotFile::SnapshotFile(const std::string& path) : path_(path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw SnapshotError(path + ": cannot open snapshot");
  std::stringstream ss;
  ss << f.rdbuf();
  bytes_ = ss.str();
  try {
    ArchiveReader in(bytes_);
    header_ = readHeader(in, path);
  } catch (const ArchiveError& e) {
    throw SnapshotError(path + ": " + e.what());
  }
}

void SnapshotFile::restore(Simulation& sim, Recorder& recorder) const {
  try {
    ArchiveReader in(bytes_);
    readHeader(in, path_);
    in(sim);
    recorder.load(in);
    in.tag("end");
    if (!in.atEnd()) throw ArchiveError("trailing bytes after the state");
  } catch (const ArchiveError& e) {
    throw SnapshotError(path_ + ": " + e.what());
  }
}

}  // namespace terrace
