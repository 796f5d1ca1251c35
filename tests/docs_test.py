#!/usr/bin/env python3
"""The documentation stands alone: README.md and docs/*.md link only to files
that exist in the repository (anchors aside), and speak of no draft outside
it and of no work still to come. Usage: docs_test.py SOURCE-DIR"""
import os
import re
import sys

root = sys.argv[1]
pages = [os.path.join(root, "README.md")] + sorted(
    os.path.join(root, "docs", f) for f in os.listdir(os.path.join(root, "docs")) if f.endswith(".md"))
forbidden = [r"(?-i:LANGUAGE\.md)", r"shared/", r"\bdraft\b", r"until the navigator", r"not yet (built|implemented|written)",
             r"\bTODO\b", r"work in progress"]
bad = []
for page in pages:
    text = open(page, encoding="utf-8").read()
    rel = os.path.relpath(page, root)
    for n, line in enumerate(text.splitlines(), 1):
        for pat in forbidden:
            if re.search(pat, line, re.I):
                bad.append(f"{rel}:{n}: mentions /{pat}/: {line.strip()}")
        for target in re.findall(r"\]\(([^)\s]+)\)", line):
            if re.match(r"^[a-z]+:", target) or target.startswith("#"):
                continue
            path = os.path.normpath(os.path.join(os.path.dirname(page), target.split("#")[0]))
            if not os.path.exists(path):
                bad.append(f"{rel}:{n}: the link `{target}` goes nowhere")
print("\n".join(bad) if bad else f"docs: {len(pages)} pages stand alone")
sys.exit(1 if bad else 0)
