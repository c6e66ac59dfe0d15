#!/usr/bin/env python3
"""survey.py — exporter scenes stage: list, per exporter scene, the POV-Ray
words it uses that povtrace's keyword table (src/lang/keywords.h) marks as
not supported yet, the standard include files it pulls in, its size and its
longest line.  A reading aid for the issue-7 work plan in README.md.

Usage: scenes/exporters/survey.py        (from anywhere in the repo)
It follows #include of files in the scene's own folder; the standard
include files are named, not read."""
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
REFS = os.path.join(TOP, 'reference', 'exporters')


def unsupported_words():
    text = open(os.path.join(TOP, 'src', 'lang', 'keywords.h')).read()
    m = re.search(r'#define PT_UNSUPPORTED\(X\)(.*?)(\n\n|\Z)', text, re.S)
    return set(re.findall(r'X\("([a-z_0-9]+)"\)', m.group(1))) if m else set()


def strip_comments(text):
    # POV-Ray block comments nest; strings are left alone.
    out, i, depth, n = [], 0, 0, len(text)
    while i < n:
        if text.startswith('/*', i):
            depth += 1; i += 2; continue
        if depth and text.startswith('*/', i):
            depth -= 1; i += 2; continue
        if depth:
            i += 1; continue
        if text.startswith('//', i):
            j = text.find('\n', i)
            i = n if j < 0 else j
            continue
        if text[i] == '"':
            j = text.find('"', i + 1)
            j = n if j < 0 else j + 1
            out.append(text[i:j]); i = j; continue
        out.append(text[i]); i += 1
    return ''.join(out)


def scan(folder, name, seen, words, incs, stats):
    path = os.path.join(folder, name)
    if path in seen or not os.path.isfile(path):
        return
    seen.add(path)
    raw = open(path, errors='replace').read()
    stats['bytes'] += len(raw)
    stats['longest'] = max([stats['longest']] +
                           [len(l) for l in raw.split('\n')])
    text = strip_comments(raw)
    words.update(re.findall(r'[A-Za-z_][A-Za-z_0-9]*', text))
    for inc in re.findall(r'#\s*include\s+"([^"]+)"', text):
        if os.path.isfile(os.path.join(folder, inc)):
            scan(folder, inc, seen, words, incs, stats)
        else:
            incs.add(inc)


def main():
    unsup = unsupported_words()
    for sw in sorted(os.listdir(REFS)):
        if not sw.endswith('.switches'):
            continue
        lines = open(os.path.join(REFS, sw)).read().split('\n')
        d = [l[4:] for l in lines if l.startswith('dir ')][0]
        args = [l[5:] for l in lines if l.startswith('args ')][0].split()
        folder = os.path.join(HERE, d)
        first = args[0]
        if first.endswith('.ini'):
            ini = open(os.path.join(folder, first)).read()
            pov = re.search(r'Input_File_Name=(\S+)', ini).group(1)
        else:
            pov = first[2:]
        words, incs = set(), set()
        stats = {'bytes': 0, 'longest': 0}
        scan(folder, pov, set(), words, incs, stats)
        print('%s: %s, %d bytes, longest line %d' %
              (sw[:-9], pov, stats['bytes'], stats['longest']))
        print('  standard includes: %s' % (' '.join(sorted(incs)) or '-'))
        print('  not supported yet: %s' %
              (' '.join(sorted(words & unsup)) or '-'))
    return 0


if __name__ == '__main__':
    sys.exit(main())
