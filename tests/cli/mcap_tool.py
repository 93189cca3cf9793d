#!/usr/bin/env python3
"""Small MCAP helper for the CLI tests (standard library only).

It walks the top-level records of an MCAP file (it does not decompress chunks:
per-chunk message counts come from the MessageIndex records that follow each
Chunk, which is how terrace's writer lays a chunked file out).

  layout LOG                        records, chunk table and totals (for humans)
  chunks LOG [TOPIC]                one line per complete Chunk: END_OFFSET MESSAGES TOPIC_MESSAGES
  trunc-plan LOG TOPIC [--head N] [--spread N]
                                    truncation offsets, one line each:
                                    OFFSET EXPECTED_MESSAGES EXPECTED_TOPIC_MESSAGES EXPECTED_CHUNKS
  cut-expect LOG TOPIC SIZE         same line for a file cut at SIZE (e.g. a killed run's log)
  flip-plan LOG N                   N spread (offset bit) pairs plus offsets on record boundaries
  flip LOG OUT OFFSET BIT           copy LOG to OUT with one bit flipped
  set-version LOG OUT VERSION [--fix-crc]
                                    rewrite terrace.format's format_version (same length); with
                                    --fix-crc also recompute DataEnd.data_section_crc and zero
                                    Footer.summary_crc (0 = not computed, per the MCAP spec)
  json-valid FILE                   exit 0 if FILE is one valid UTF-8 JSON document, else 1
"""
import json
import struct
import sys
import zlib

MAGIC = b"\x89MCAP0\r\n"
OPS = {1: "Header", 2: "Footer", 3: "Schema", 4: "Channel", 5: "Message", 6: "Chunk", 7: "MessageIndex",
       8: "ChunkIndex", 9: "Attachment", 10: "AttachmentIndex", 11: "Statistics", 12: "Metadata",
       13: "MetadataIndex", 14: "SummaryOffset", 15: "DataEnd"}


def die(msg):
    print("mcap_tool: " + msg, file=sys.stderr)
    sys.exit(2)


def records(d):
    """Yields (offset, opcode, content_start, content_length) of each top-level record."""
    if d[:8] != MAGIC:
        die("not an MCAP file (bad magic)")
    pos = 8
    while pos + 9 <= len(d) - 8:
        op = d[pos]
        (ln,) = struct.unpack_from("<Q", d, pos + 1)
        if pos + 9 + ln > len(d):
            die("record at %d overruns the file" % pos)
        yield pos, op, pos + 9, ln
        if op == 2:  # Footer
            return
        pos += 9 + ln


def str32(d, at):
    (n,) = struct.unpack_from("<I", d, at)
    return d[at + 4:at + 4 + n].decode("utf-8", "replace"), at + 4 + n


def channel_ids(d, topic):
    """Channel ids whose topic is `topic`, from the summary's Channel records (and any in the data section)."""
    ids = set()
    for _, op, c, _ in records(d):
        if op == 4:
            (cid,) = struct.unpack_from("<H", d, c)
            t, _ = str32(d, c + 4)
            if t == topic:
                ids.add(cid)
    return ids


def chunk_table(d, topic=None):
    """[(chunk_end_offset, messages, topic_messages)] for each Chunk, counted from its MessageIndex records."""
    ids = channel_ids(d, topic) if topic else set()
    table = []
    for off, op, c, ln in records(d):
        if op == 6:
            table.append([off + 9 + ln, 0, 0])
        elif op == 7 and table:
            (cid,) = struct.unpack_from("<H", d, c)
            (alen,) = struct.unpack_from("<I", d, c + 2)
            n = alen // 16
            table[-1][1] += n
            if cid in ids:
                table[-1][2] += n
    return table


def expect(table, size):
    msgs = topic = chunks = 0
    for end, n, t in table:
        if end <= size:
            msgs += n
            topic += t
            chunks += 1
    return msgs, topic, chunks


def footer_offset(d):
    off = len(d) - 8 - 29
    if off < 8 or d[off] != 2 or d[-8:] != MAGIC:
        die("no Footer record before the trailing magic")
    return off


def cmd_layout(args):
    d = open(args[0], "rb").read()
    for off, op, c, ln in records(d):
        extra = ""
        if op == 12:
            extra = str32(d, c)[0]
        if op != 7:
            print("%10d %-16s %8d %s" % (off, OPS.get(op, hex(op)), ln, extra))
    for end, n, _ in chunk_table(d):
        print("chunk ending at %d: %d messages" % (end, n))


def cmd_chunks(args):
    d = open(args[0], "rb").read()
    for end, n, t in chunk_table(d, args[1] if len(args) > 1 else None):
        print(end, n, t)


def trunc_offsets(d, table, head, spread, step=1):
    """Every `step`-th offset below `head`, `spread` evenly spread ones, both sides of each
    chunk end, the Footer's fields, the trailing magic and size-1."""
    n = len(d)
    fo = footer_offset(d)
    offs = set(range(0, min(head, n), step))
    offs.update(int(i * n / spread) for i in range(spread))
    offs.update([n - 1, n - 8, n - 9, fo, fo + 1, fo + 9, fo + 17, fo + 25, fo + 28])
    for end, _, _ in table:  # complete chunk with no MessageIndex yet, and one byte either side
        offs.update([end - 1, end, end + 1])
    return sorted(x for x in offs if 0 <= x < n)


def flip_offsets(d, count):
    """[(offset, bit)]: `count` evenly spread offsets, plus the opcode, first length byte and
    first content byte of the first record of each kind, plus every 4th byte of the last 40."""
    n = len(d)
    offs = {int(i * n / count) for i in range(count)}
    kinds = set()
    for off, op, c, ln in records(d):
        if op not in kinds:
            kinds.add(op)
            offs.update([off, off + 1, c])
    offs.update(range(n - 40, n, 4))
    return [(o, (i * 5) % 8) for i, o in enumerate(sorted(x for x in offs if 0 <= x < n))]


def cmd_trunc_plan(args):
    path, topic = args[0], args[1]
    head, spread = 300, 200
    rest = args[2:]
    while rest:
        if rest[0] == "--head":
            head = int(rest[1])
        elif rest[0] == "--spread":
            spread = int(rest[1])
        else:
            die("trunc-plan: unknown option " + rest[0])
        rest = rest[2:]
    d = open(path, "rb").read()
    table = chunk_table(d, topic)
    for o in trunc_offsets(d, table, head, spread):
        m, t, c = expect(table, o)
        print(o, m, t, c)


def cmd_cut_expect(args):
    d = open(args[0], "rb").read()
    size = int(args[2])
    m, t, c = expect(chunk_table(d, args[1]), size)
    print(size, m, t, c)


def cmd_flip_plan(args):
    d = open(args[0], "rb").read()
    for o, bit in flip_offsets(d, int(args[1])):
        print(o, bit)


def cmd_flip(args):
    d = bytearray(open(args[0], "rb").read())
    off, bit = int(args[2]), int(args[3])
    d[off] ^= 1 << bit
    open(args[1], "wb").write(d)


def cmd_set_version(args):
    src, out, version = args[0], args[1], args[2].encode()
    fix = "--fix-crc" in args[3:]
    d = bytearray(open(src, "rb").read())
    found = None
    for off, op, c, ln in records(d):
        if op == 12:
            name, at = str32(d, c)
            if name != "terrace.format":
                continue
            (mlen,) = struct.unpack_from("<I", d, at)
            p, end = at + 4, at + 4 + mlen
            while p < end:
                k, p2 = str32(d, p)
                (vlen,) = struct.unpack_from("<I", d, p2)
                if k == "format_version":
                    if vlen != len(version):
                        die("format_version is %d bytes, the new value %d" % (vlen, len(version)))
                    found = p2 + 4
                    break
                p = p2 + 4 + vlen
            break
    if found is None:
        die("no terrace.format format_version entry in " + src)
    d[found:found + len(version)] = version
    if fix:
        for off, op, c, ln in records(d):
            if op == 15:  # DataEnd: crc32 of every byte before the DataEnd record
                struct.pack_into("<I", d, c, zlib.crc32(bytes(d[:off])))
                break
        else:
            die("no DataEnd record")
        fo = footer_offset(d)
        struct.pack_into("<I", d, fo + 9 + 16, 0)
    open(out, "wb").write(d)
    print(found)


def cmd_json_valid(args):
    raw = open(args[0], "rb").read()
    try:
        json.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as e:
        print("not valid UTF-8 JSON: %s" % e)
        sys.exit(1)


def main():
    if len(sys.argv) < 3:
        die(__doc__)
    cmds = {"layout": cmd_layout, "chunks": cmd_chunks, "trunc-plan": cmd_trunc_plan, "cut-expect": cmd_cut_expect,
            "flip-plan": cmd_flip_plan, "flip": cmd_flip, "set-version": cmd_set_version, "json-valid": cmd_json_valid}
    if sys.argv[1] not in cmds:
        die("unknown command " + sys.argv[1])
    cmds[sys.argv[1]](sys.argv[2:])


if __name__ == "__main__":
    main()
