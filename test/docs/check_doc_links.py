#!/usr/bin/python3
"""The documentation's links hold: over ROOT/README.md and ROOT/docs/**/*.md, every relative link
[x](path) and image ![x](path) points at an existing file of ROOT, every #anchor (same page or
another Markdown file) at a heading that exists there (GitHub's anchor rule), and every page in
docs/ is reachable from the README by links.

usage: check_doc_links.py ROOT            exit 0 if all hold, 1 with one line per fault
       check_doc_links.py --max-lines N FILE   exit 1 if FILE has more than N lines
"""
import collections
import pathlib
import re
import sys

LINK = re.compile(r'!?\[(?:[^\]\\]|\\.)*\]\(([^)\s]+)(?:\s+"[^"]*")?\)')
FENCE = re.compile(r'^\s*(```|~~~)')


def prose_lines(path):
    """(line number, text) of the lines outside fenced blocks, inline code removed."""
    fenced = False
    for n, line in enumerate(path.read_text(encoding='utf-8').split('\n'), 1):
        if FENCE.match(line):
            fenced = not fenced
            continue
        if not fenced:
            yield n, re.sub(r'`[^`]*`', '', line)


def github_anchor(heading):
    """GitHub's rule: markup dropped, lowercase, punctuation removed, spaces to '-'."""
    text = re.sub(r'!?\[([^\]]*)\]\([^)]*\)', r'\1', heading)  # a link's text stays
    text = text.replace('`', '').replace('*', '')
    text = text.strip().lower()
    text = re.sub(r'[^\w\- ]', '', text)  # \w keeps letters (any script), digits and '_'
    return text.replace(' ', '-')


def anchors(path, cache={}):
    if path not in cache:
        seen = collections.Counter()
        found = set()
        fenced = False
        for line in path.read_text(encoding='utf-8').split('\n'):
            if FENCE.match(line):
                fenced = not fenced
                continue
            m = None if fenced else re.match(r'^#{1,6}\s+(.*?)\s*#*\s*$', line)
            if m:
                a = github_anchor(m.group(1))
                found.add(a if seen[a] == 0 else f'{a}-{seen[a]}')
                seen[a] += 1
        cache[path] = found
    return cache[path]


def check(root):
    root = root.resolve()
    readme = root / 'README.md'
    pages = [readme] + sorted((root / 'docs').rglob('*.md'))
    faults = []
    edges = collections.defaultdict(set)
    for page in pages:
        if not page.is_file():
            faults.append(f'{page}: missing')
            continue
        rel = page.relative_to(root)
        for n, line in prose_lines(page):
            for m in LINK.finditer(line):
                target = m.group(1)
                if re.match(r'^[a-z][a-z0-9+.-]*:', target):  # https:, mailto: ...
                    continue
                path_part, _, anchor = target.partition('#')
                dest = (page.parent / path_part).resolve() if path_part else page
                where = f'{rel}:{n}'
                try:
                    dest.relative_to(root)
                except ValueError:
                    faults.append(f'{where}: link to {target} leaves the repository')
                    continue
                if not dest.exists():
                    faults.append(f'{where}: link to a missing file: {target}')
                    continue
                if dest.suffix == '.md':
                    edges[page].add(dest)
                if anchor:
                    if dest.suffix != '.md' or not dest.is_file():
                        faults.append(f'{where}: anchor #{anchor} on {target}, which is no Markdown file')
                    elif anchor not in anchors(dest):
                        faults.append(f'{where}: link to a missing heading: {target} '
                                      f'(no heading of {dest.relative_to(root)} has the anchor #{anchor})')
    reached, todo = {readme}, [readme]
    while todo:
        for dest in edges[todo.pop()]:
            if dest not in reached:
                reached.add(dest)
                todo.append(dest)
    for page in pages[1:]:
        if page not in reached:
            faults.append(f'{page.relative_to(root)}: not reachable from README.md by links')
    return pages, faults


def main(argv):
    if len(argv) == 4 and argv[1] == '--max-lines':
        lines = pathlib.Path(argv[3]).read_text(encoding='utf-8').count('\n')
        if lines > int(argv[2]):
            print(f'{argv[3]}: {lines} lines, more than {argv[2]}', file=sys.stderr)
            return 1
        print(f'{argv[3]}: {lines} lines (at most {argv[2]})')
        return 0
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    pages, faults = check(pathlib.Path(argv[1]))
    for f in faults:
        print(f'doc links: {f}', file=sys.stderr)
    if faults:
        print(f'doc links: {len(faults)} faults in {len(pages)} pages', file=sys.stderr)
        return 1
    print(f'doc links: {len(pages)} pages, every link, anchor and page holds')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
