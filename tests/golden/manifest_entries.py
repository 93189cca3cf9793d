#!/usr/bin/env python3
"""Prints golden/MANIFEST.yaml's entries as scenario|log|seed|hash|duration
lines (duration empty when the golden covers the whole scenario); with a log
name (perceive_step.mcap), only that entry. Run from the repository root."""
import re
import sys

text = open("golden/MANIFEST.yaml").read()
for block in text.split("\n  - ")[1:]:
    def get(key):
        m = re.search(r"^\s*%s: \"?([^\"\n]*)\"?" % key, block, re.M)
        return m.group(1) if m else ""
    if len(sys.argv) > 1 and get("log") != sys.argv[1]:
        continue
    print("|".join([get("scenario"), get("log"), get("seed"), get("hash"), get("duration")]))
