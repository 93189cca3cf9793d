#!/usr/bin/env python3
"""doc_commands: every terrace command shown in README.md and docs/*.md still works.

  doc_commands.py TERRACE_BINARY SOURCE_DIR

Each command shown — a line of a fenced block that starts with `$ terrace`,
`terrace` or `build/release/terrace` (with its `\\` continuations), and every
inline `terrace ...` code span — is checked against the binary:
  - its subcommand exists, and every --flag it uses is one `terrace SUB --help`
    lists (a synopsis line too: `terrace run SCENARIO [--seed N] ...`);
  - every argument that names a file of the repository (scenarios/..., golden/...,
    bench/..., tests/...) exists, unless an earlier command of the same page
    writes it.
The README's tour (its `$ terrace` lines, in order) is then run for real in a
scratch folder beside the repository's scenarios and goldens: each command must
exit as the README says (0, or the code its text gives: "# exits N" on the line,
or 1 for `terrace campaign` and `terrace verify` examples the prose calls
failing). `bisect` is checked but not run (it builds commits).
Prints one line per problem and "doc_commands: N passed, M failed".
"""
import os
import re
import shlex
import subprocess
import sys
import tempfile

terrace, src = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
passed, failed = 0, 0
help_cache = {}
subs_cache = {}


def fail(where, what):
    global failed
    failed += 1
    print("FAIL: %s: %s" % (where, what), file=sys.stderr)


def ok(what=None):
    global passed
    passed += 1
    if what:
        print("   ok: " + what)


def options_of(sub):
    """The --flags `terrace SUB --help` lists (None: no such subcommand)."""
    key = tuple(sub)
    if key not in help_cache:
        r = subprocess.run([terrace, *sub, "--help"], capture_output=True, text=True, timeout=30)
        help_cache[key] = None if r.returncode != 0 else set(re.findall(r"(--[a-z][a-z0-9-]*)", r.stdout)) | {"--help"}
    return help_cache[key]


def subcommands_of(sub):
    """The subcommands `terrace SUB --help` lists (its "Subcommands:" section)."""
    key = tuple(sub)
    if key not in subs_cache:
        r = subprocess.run([terrace, *sub, "--help"], capture_output=True, text=True, timeout=30)
        names, inside = set(), False
        for line in r.stdout.splitlines():
            if line.startswith("Subcommands:"):
                inside = True
            elif inside and re.match(r"^  ([a-z][a-z-]*) ", line):
                names.add(line.split()[0])
            elif inside and line.strip() == "":
                inside = False
        subs_cache[key] = names
    return subs_cache[key]


def commands(path):
    """(line number, text, in_fence) of every terrace command on a page."""
    out, fence, pending = [], False, None
    for n, line in enumerate(open(path, encoding="utf-8"), 1):
        line = line.rstrip("\n")
        if line.lstrip().startswith("```"):
            fence = not fence
            continue
        if fence:
            if pending is not None:
                pending[1] += " " + line.strip().rstrip("\\")
                if not line.rstrip().endswith("\\"):
                    out.append(tuple(pending) + (True,))
                    pending = None
                continue
            m = re.match(r"^\s*(?:\$ )?((?:build/release/)?terrace(?: .*)?)$", line)
            if m and not re.match(r"^\s*terrace [a-z]+: ", line):  # "terrace verify: ..." is output, not a command
                if line.rstrip().endswith("\\"):
                    pending = [n, m.group(1).rstrip("\\")]
                else:
                    out.append((n, m.group(1), True))
            continue
        for m in re.finditer(r"`((?:build/release/)?terrace [^`]+)`", line):
            out.append((n, m.group(1), False))
    return out


def words(cmd):
    """The command's words up to a shell operator or a comment."""
    cmd = re.sub(r"\s+#.*$", "", cmd)
    try:
        toks = shlex.split(cmd, comments=False)
    except ValueError:
        toks = cmd.split()
    cut = []
    for t in toks:
        if t in ("&&", "|", "||", ";", ">", "2>&1", ">>") or t.startswith(">"):
            break
        cut.append(t)
    return cut


REPO_FILE = re.compile(r"^(scenarios|golden|bench|tests|scripts|docs)/[^\s\[\]|]+$")


def check_command(where, cmd, written):
    toks = words(cmd)
    if not toks:
        return
    toks = toks[1:]  # the binary
    if not toks or toks[0].startswith("-"):
        return  # `terrace --version`, `terrace --help`
    sub = [toks[0]]
    if len(toks) > 1 and toks[1] in subcommands_of(sub):
        sub.append(toks[1])
    opts = options_of(sub)
    if opts is None:
        fail(where, "`terrace %s` is not a subcommand (%s)" % (" ".join(sub), cmd))
        return
    problems = []
    for t in toks[len(sub):]:
        t = t.strip("[]().,;")
        flag = t.split("=")[0]
        if flag.startswith("--") and re.match(r"^--[a-z][a-z0-9-]*$", flag) and flag not in opts:
            problems.append("%s is not an option of terrace %s" % (flag, " ".join(sub)))
        elif REPO_FILE.match(t) and "*" not in t and not os.path.exists(os.path.join(src, t)) and t not in written:
            problems.append("%s does not exist" % t)
    for i, t in enumerate(toks):
        if t in ("--record", "-o", "--output", "--summary-json", "--snapshot") and i + 1 < len(toks):
            written.add(toks[i + 1])
    if problems:
        fail(where, "; ".join(problems) + " (" + cmd + ")")
    else:
        ok()


pages = [os.path.join(src, "README.md")] + sorted(
    os.path.join(src, "docs", f) for f in os.listdir(os.path.join(src, "docs")) if f.endswith(".md"))
for page in pages:
    written = set()
    found = commands(page)
    for n, cmd, _ in found:
        check_command("%s:%d" % (os.path.relpath(page, src), n), cmd, written)
    print("   %s: %d commands" % (os.path.relpath(page, src), len(found)))

# The README's tour, for real (TERRACE_DOC_TOUR=0: checked only, as in the sanitizer build).
readme = os.path.join(src, "README.md")
tour = [(n, c) for n, c, fenced in commands(readme) if fenced] if os.environ.get("TERRACE_DOC_TOUR") != "0" else []
text = open(readme, encoding="utf-8").read().splitlines()
work = tempfile.mkdtemp(prefix="terrace-doc-")
for d in ("scenarios", "golden"):
    os.symlink(os.path.join(src, d), os.path.join(work, d))
os.makedirs(os.path.join(work, "out"))
env = dict(os.environ, PATH=os.path.dirname(terrace) + os.pathsep + os.environ.get("PATH", ""))
for n, cmd in tour:
    line = text[n - 1]
    if not line.startswith("$ "):
        continue  # a synopsis (the Commands block)
    toks = words(cmd)
    if len(toks) > 1 and toks[1] == "bisect":
        continue
    m = re.search(r"#\s*exits (\d)", line)
    want = {int(m.group(1))} if m else {0, 1} if toks[1] in ("campaign", "verify", "minimize") else {0}
    r = subprocess.run([terrace] + toks[1:], cwd=work, env=env, capture_output=True, text=True, timeout=900)
    if r.returncode in want:
        ok("README.md:%d %s -> %d" % (n, " ".join(toks[:3]), r.returncode))
    else:
        fail("README.md:%d" % n, "exit %d, want %s: %s" % (r.returncode, sorted(want), (r.stderr or r.stdout)[-400:]))
subprocess.run(["rm", "-rf", work])
print("doc_commands: %d passed, %d failed" % (passed, failed))
sys.exit(1 if failed else 0)
