#!/usr/bin/env python3
"""Damaged-log sweeps for cli_bad_logs (bad_logs.sh). Standard library only.

  bad_log_sweep.py trunc TERRACE LOG TOPIC --head N [--head-step N] --spread N --jobs N --repro "CMD THAT MADE LOG"
  bad_log_sweep.py flip  TERRACE LOG --count N --jobs N --repro "..."

trunc: for each offset of mcap_tool's trunc-plan (every --head-step-th of the first --head
  bytes, --spread spread ones, the chunk ends and the footer), LOG cut there must make
  `info --json`, `verify CUT --golden LOG` and `export CUT --channel TOPIC` each
  exit 3 within 10 s (a 10 s timeout per command), never crash, and print
  "terrace CMD: CUT: truncated at byte N (RECORD): ..." on stderr; info --json must
  say status "truncated" and count exactly the messages of the chunks complete
  before the cut; export must print exactly those chunks' TOPIC rows (+ header).
flip: for each (offset, bit) of mcap_tool's flip-plan, LOG with that bit flipped:
  `info --json` exits 0 or 3 (never crashes/hangs); 0 only if hash, message count
  and per-channel counts equal LOG's; on 3 stderr says "PATH: STATUS at byte N
  (RECORD): ..."; `verify FLIPPED --golden LOG` exits 0 only when info vouched for
  the content, and 3 whenever info exits 3.

Prints a tally, every failure category with up to 3 examples and a reproduction,
and the line "N passed, N failed". Exit 1 when anything failed.
"""
import concurrent.futures as cf
import json
import os
import re
import subprocess
import sys
import tempfile
from collections import defaultdict

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mcap_tool  # noqa: E402

CRASH_RE = re.compile(rb"Segmentation fault|Aborted|terminate called|core dumped|AddressSanitizer|runtime error:")


def run(cmd):
    """Runs cmd with a 10 s limit (subprocess's timeout: the same as `timeout 10`, one
    process fewer per call); returns (rc, stdout, stderr, crash_reason or None)."""
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=10)
    except subprocess.TimeoutExpired as e:
        return 124, e.stdout or b"", e.stderr or b"", "timed out after 10 s"
    crash = None
    if p.returncode < 0:
        crash = "killed by signal %d" % -p.returncode
    elif p.returncode >= 124:
        crash = "exit code %d" % p.returncode
    else:
        m = CRASH_RE.search(p.stdout + p.stderr)
        if m:
            crash = "printed %r" % m.group(0).decode()
    return p.returncode, p.stdout, p.stderr, crash


def short(b, n=240):
    return b.decode("utf-8", "replace").strip().replace("\n", " | ")[:n]


def info_fields(out):
    """(status, messages, hash, channels) from info --json stdout, tolerant of bad UTF-8."""
    try:
        j = json.loads(out.decode("utf-8", "replace"))
        return j.get("status"), j.get("messages"), j.get("hash"), j.get("channels")
    except ValueError:
        return None, None, None, None


class Results:
    def __init__(self):
        self.passed = 0
        self.fails = defaultdict(list)

    def ok(self, cond, category, detail, repro):
        if cond:
            self.passed += 1
        else:
            self.fails[category].append((detail, repro))
        return cond

    def merge(self, other):
        self.passed += other.passed
        for k, v in other.fails.items():
            self.fails[k].extend(v)

    def report(self, what):
        nfail = sum(len(v) for v in self.fails.values())
        for cat, items in sorted(self.fails.items(), key=lambda kv: -len(kv[1])):
            print("FAIL: %s: %s (%d times), e.g.:" % (what, cat, len(items)), file=sys.stderr)
            for detail, repro in items[:3]:
                print("      %s" % detail, file=sys.stderr)
                print("      reproduce: %s" % repro, file=sys.stderr)
        print("%d passed, %d failed" % (self.passed, nfail))
        return nfail == 0


def problem_re(cmd, path, statuses):
    """'PATH: STATUS at byte N (RECORD): ...', or for a corrupt log whose records
    are well formed but whose bytes disagree with its hash chain,
    'PATH: corrupt: its hash chain does not recompute: window A-B s...: ...'."""
    chain = rb"|corrupt: its hash chain does not recompute: window [0-9.]+-[0-9.]+ s" if "corrupt" in statuses else b""
    return re.compile(rb"^terrace " + cmd.encode() + rb": " + re.escape(path.encode()) + rb": (?:(?:" +
                      "|".join(statuses).encode() + rb") at byte \d+ \((?:[^()]|\([^()]*\))+\): " + chain + rb")", re.M)


def check_bad(res, label, cmd_word, path, statuses, cmd, repro):
    """One command on a bad log: no crash, exit 3, a 'PATH: STATUS at byte N (RECORD)' message."""
    rc, out, err, crash = run(cmd)
    if not res.ok(crash is None, "%s crashed or hung" % label, crash, repro):
        return None
    res.ok(rc == 3, "%s exit code is not 3" % label, "exit %d; stderr: %s" % (rc, short(err)), repro)
    res.ok(problem_re(cmd_word, path, statuses).search(err) is not None,
           "%s stderr does not say 'PATH: %s at byte N (RECORD): ...'" % (label, statuses[0]),
           "stderr: %s" % short(err), repro)
    return rc, out, err


def trunc_one(terrace, log, data, topic, plan_line, tmp, name, make):
    o, em, et, ec = plan_line
    res = Results()
    path = os.path.join(tmp, "%s.cut%d.mcap" % (name, o))
    with open(path, "wb") as f:
        f.write(data[:o])
    base = "%s; head -c %d %s > cut.mcap; %s " % (make, o, os.path.basename(log), terrace)
    r = check_bad(res, "info --json", "info", path, ["truncated"], [terrace, "info", "--json", path],
                  base + "info --json cut.mcap")
    if r:
        status, msgs, _, _ = info_fields(r[1])
        res.ok(status == "truncated", 'info --json status is not "truncated"', "got %r" % status,
               base + "info --json cut.mcap")
        res.ok(msgs == em, "info --json messages != messages of the chunks complete before the cut",
               "got %r, want %d (%d complete chunks)" % (msgs, em, ec), base + "info --json cut.mcap")
    check_bad(res, "verify", "verify", path, ["truncated"], [terrace, "verify", path, "--golden", log],
              base + "verify cut.mcap --golden " + os.path.basename(log))
    r = check_bad(res, "export", "export", path, ["truncated"], [terrace, "export", path, "--channel", topic],
                  base + "export cut.mcap --channel " + topic)
    if r:
        lines = r[1].count(b"\n")
        want = 0 if ec == 0 else et + 1
        res.ok(lines == want, "export does not print exactly the complete chunks' rows",
               "printed %d lines, want %d (%d %s rows in %d complete chunks, plus the header if any)"
               % (lines, want, et, topic, ec), base + "export cut.mcap --channel " + topic)
    os.remove(path)
    return res


def flip_one(terrace, log, data, ref, off, bit, tmp, name, make, tally):
    res = Results()
    path = os.path.join(tmp, "%s.flip%d.mcap" % (name, off))
    b = bytearray(data)
    b[off] ^= 1 << bit
    with open(path, "wb") as f:
        f.write(b)
    base = "%s; python3 tests/cli/mcap_tool.py flip %s flipped.mcap %d %d; %s " % (
        make, os.path.basename(log), off, bit, terrace)
    rc, out, err, crash = run([terrace, "info", "--json", path])
    tally["info exit %s" % (rc if crash is None else "crash")] += 1
    vouched = False
    if res.ok(crash is None, "info crashed or hung on a flipped bit", crash, base + "info --json flipped.mcap"):
        if rc == 0:
            got = info_fields(out)
            vouched = res.ok(got[1:] == ref[1:], "info exits 0 on a flipped bit but the content changed",
                             "messages/hash/channels %r vs intact %r" % (got[1:3], ref[1:3]),
                             base + "info --json flipped.mcap")
        elif rc == 3:
            res.ok(problem_re("info", path, ["corrupt", "truncated", "unsupported format version"]).search(err),
                   "info exits 3 on a flipped bit without 'PATH: STATUS at byte N (RECORD): ...'",
                   "stderr: %s" % short(err), base + "info --json flipped.mcap")
        else:
            res.ok(False, "info exit code on a flipped bit is neither 0 nor 3",
                   "exit %d; stderr: %s" % (rc, short(err)), base + "info --json flipped.mcap")
    vrc, vout, verr, vcrash = run([terrace, "verify", path, "--golden", log])
    vrepro = base + "verify flipped.mcap --golden " + os.path.basename(log)
    if res.ok(vcrash is None, "verify crashed or hung on a flipped bit", vcrash, vrepro):
        if vrc == 0:
            res.ok(vouched, "verify exits 0 on a flipped log whose content info does not vouch for",
                   "info exit %d; verify: %s" % (rc, short(vout + verr)), vrepro)
        else:
            res.ok(rc != 3 or vrc == 3, "verify exit code is not 3 on a log that info reports bad",
                   "verify exit %d: %s" % (vrc, short(vout + verr)), vrepro)
    os.remove(path)
    return res


def main():
    mode, terrace, log = sys.argv[1], sys.argv[2], sys.argv[3]
    rest = sys.argv[4:]
    topic = None
    if mode == "trunc":
        topic, rest = rest[0], rest[1:]
    opts = {"--head": "300", "--head-step": "1", "--spread": "200", "--count": "200", "--jobs": "2", "--repro": ""}
    while rest:
        if rest[0] not in opts or len(rest) < 2:
            sys.exit("bad_log_sweep: bad option %r" % rest[0])
        opts[rest[0]] = rest[1]
        rest = rest[2:]
    data = open(log, "rb").read()
    name = os.path.basename(log).rsplit(".", 1)[0]
    make = opts["--repro"]
    jobs = max(1, int(opts["--jobs"]))
    total = Results()
    with tempfile.TemporaryDirectory(prefix="sweep-", dir=os.path.dirname(os.path.abspath(log))) as tmp:
        with cf.ThreadPoolExecutor(jobs) as ex:
            if mode == "trunc":
                table = mcap_tool.chunk_table(data, topic)
                plan = [(o,) + mcap_tool.expect(table, o)
                        for o in mcap_tool.trunc_offsets(data, table, int(opts["--head"]), int(opts["--spread"]),
                                                       max(1, int(opts["--head-step"])))]
                head = len(range(0, min(int(opts["--head"]), len(data)), max(1, int(opts["--head-step"]))))
                print("   %s: %d truncated files (%d leading offsets, %d spread, chunk ends and footer)"
                      % (os.path.basename(log), len(plan), head, int(opts["--spread"])))
                futs = [ex.submit(trunc_one, terrace, log, data, topic, p, tmp, name, make) for p in plan]
            elif mode == "flip":
                rc, out, err, crash = run([terrace, "info", "--json", log])
                if rc != 0:
                    sys.exit("bad_log_sweep: info on the intact log %s exited %d: %s" % (log, rc, short(err)))
                ref = info_fields(out)
                plan = mcap_tool.flip_offsets(data, int(opts["--count"]))
                print("   %s: %d flipped files" % (os.path.basename(log), len(plan)))
                tally = defaultdict(int)
                futs = [ex.submit(flip_one, terrace, log, data, ref, o, bit, tmp, name, make, tally) for o, bit in plan]
            else:
                sys.exit("bad_log_sweep: unknown mode " + mode)
            for f in futs:
                total.merge(f.result())
    if mode == "flip":
        print("   " + ", ".join("%s: %d" % kv for kv in sorted(tally.items())))
    sys.exit(0 if total.report("%s %s" % (mode, os.path.basename(log))) else 1)


if __name__ == "__main__":
    main()
