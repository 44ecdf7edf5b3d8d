#!/usr/bin/env python3
"""Every section of a docs page cited in the tree (the page's path under
docs/, then the section's name in double quotes) exists on that page: a
heading (without its trailing "(files)") or a bold lead-in (**Section.**). Comments and docs cite sections by name; a renamed or moved
section leaves them pointing at nothing, which no compiler notices.

Usage: tools/check_doc_refs.py [FILE...]   (default: every tracked file)
Exit 1 and one line per dangling reference when any is found."""
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# docs/NAME.md, then a quoted name that may wrap onto a comment's next line.
CITE = re.compile(r'docs/([\w-]+\.md)\s*(?:\n[ \t]*(?://+|#|\*|>)?[ \t]*)?"([^"\n]+(?:\n[ \t]*(?://+|#|\*|>)?[ \t]*[^"\n]+)?)"')
WRAP = re.compile(r'\s*\n[ \t]*(?://+|#|\*|>)?[ \t]*')


def norm(text):
    return re.sub(r'\s+', ' ', WRAP.sub(' ', text)).strip().rstrip('.').lower()


def sections(page):
    names = set()
    text = page.read_text(encoding='utf-8')
    for h in re.findall(r'^#{1,6} (.+)$', text, re.M):
        names.add(norm(h))
        names.add(norm(re.sub(r'\s*\([^)]*\)\s*$', '', h)))
    for b in re.findall(r'\*\*([^*]+?)\.?\*\*', text):
        names.add(norm(b))
    return names


def main(argv):
    files = argv or subprocess.run(['git', 'ls-files'], cwd=ROOT, check=True,
                                   capture_output=True, text=True).stdout.split()
    cache, bad = {}, []
    for name in files:
        path = ROOT / name
        if path.suffix not in {'.h', '.cpp', '.md', '.txt', '.sh', '.py', '.yaml', '.cmake', ''}:
            continue
        if not path.is_file():
            continue
        try:
            text = path.read_text(encoding='utf-8')
        except UnicodeDecodeError:
            continue
        for m in CITE.finditer(text):
            page = ROOT / 'docs' / m.group(1)
            line = text.count('\n', 0, m.start()) + 1
            if not page.is_file():
                bad.append(f'{name}:{line}: docs/{m.group(1)} does not exist')
                continue
            if page not in cache:
                cache[page] = sections(page)
            if norm(m.group(2)) not in cache[page]:
                bad.append(f'{name}:{line}: docs/{m.group(1)} has no section "{norm(m.group(2))}"')
    for b in bad:
        print(b)
    return 1 if bad else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
