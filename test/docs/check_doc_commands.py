#!/usr/bin/python3
"""Every command block of the documentation is run by a CTest, as it is written.

Over ROOT/README.md and ROOT/docs/**/*.md:
- every fenced block names its language: sh (commands a reader runs), python (a script a reader
  runs, with the Python package), text (output, synopses
  with placeholders, folder trees), csv (file contents), cpp (snippets, checked by
  check_readme_snippets.sh), cmake (a CMakeLists fragment);
- every ```sh and ```python block comes right after a marker line, either
    <!-- run-by-test: NAME -->       NAME is a CTest of BUILD_DIR whose command is
                                     test/docs/run_doc_block.sh with NAME and this page, so the test
                                     extracts the marked blocks from the page and runs them, or
    <!-- not-run-by-test: REASON --> with its reason, listed in this checker's output;
- every docs.run.* CTest is named by a marker (no test runs a block that is gone).

usage: check_doc_commands.py ROOT BUILD_DIR [NOT_BUILT]
NOT_BUILT: comma-separated docs.run.* tests this build does not define because it does not build
their programs (EMUSIM_BUILD_EXAMPLES=OFF); their blocks are reported, not faulted.
"""
import collections
import json
import pathlib
import re
import subprocess
import sys

LANGUAGES = {'sh', 'python', 'text', 'csv', 'cpp', 'cmake'}
RUNNABLE = {'sh', 'python'}  # blocks a reader runs: each is marked
RUN = re.compile(r'^<!-- run-by-test: (\S+) -->$')
NOT_RUN = re.compile(r'^<!-- not-run-by-test: (.+\S) -->$')


def blocks(page):
    """(line, language, the non-blank line before it) of each fenced block."""
    inside, previous = False, ''
    for n, line in enumerate(page.read_text(encoding='utf-8').split('\n'), 1):
        if line.startswith('```'):
            if not inside:
                yield n, line[3:].strip(), previous
            inside, previous = not inside, ''
        elif not inside and line.strip():
            previous = line.strip()


def main(argv):
    if len(argv) not in (3, 4):
        print(__doc__, file=sys.stderr)
        return 2
    root, build = pathlib.Path(argv[1]).resolve(), pathlib.Path(argv[2]).resolve()
    not_built = set(filter(None, argv[3].split(','))) if len(argv) == 4 else set()
    shown = subprocess.run(['ctest', '--test-dir', str(build), '--show-only=json-v1'],
                           capture_output=True, text=True, check=True).stdout
    commands = {t['name']: t.get('command', []) for t in json.loads(shown)['tests']}
    faults, ran, not_run = [], collections.defaultdict(list), []
    pages = [root / 'README.md'] + sorted((root / 'docs').rglob('*.md'))
    for page in pages:
        rel = page.relative_to(root)
        for n, language, marker in blocks(page):
            where = f'{rel}:{n}'
            if language not in LANGUAGES:
                faults.append(f'{where}: a fenced block must name its language, one of '
                              f'{", ".join(sorted(LANGUAGES))} (found "{language}")')
                continue
            if language not in RUNNABLE:
                continue
            if m := RUN.match(marker):
                name = m.group(1)
                command = commands.get(name)
                if command is None and name in not_built:
                    not_run.append(f'{where}: {name} is not defined in this build (its programs are not built)')
                elif command is None:
                    faults.append(f'{where}: "{name}" is no CTest of {build}')
                elif not (any(a.endswith('run_doc_block.sh') for a in command) and name in command
                          and str(page) in command):
                    faults.append(f'{where}: the CTest "{name}" does not run this page\'s block '
                                  f'(its command: {" ".join(command)})')
                else:
                    ran[name].append(where)
            elif m := NOT_RUN.match(marker):
                not_run.append(f'{where}: {m.group(1)}')
            else:
                faults.append(f'{where}: a ```{language} block needs the line "<!-- run-by-test: NAME -->" or '
                              f'"<!-- not-run-by-test: REASON -->" right before it')
    for name in sorted(n for n in commands if n.startswith('docs.run.')):
        if name not in ran:
            faults.append(f'the CTest "{name}" runs blocks no page marks with it')
    for name, wheres in sorted(ran.items()):
        print(f'doc commands: {name} runs {", ".join(wheres)}')
    for line in not_run:
        print(f'doc commands: not run by a test: {line}')
    for f in faults:
        print(f'doc commands: {f}', file=sys.stderr)
    if faults:
        print(f'doc commands: {len(faults)} faults', file=sys.stderr)
        return 1
    total = sum(len(w) for w in ran.values())
    print(f'doc commands: {total} blocks run by {len(ran)} tests, {len(not_run)} not run (reasons above)')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
