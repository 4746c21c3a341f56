#!/usr/bin/env python3
"""Checks that deps/debian-packages.txt and the src/*/package.xml dependencies agree.

Fails if a package.xml depends on a key that the list does not map to Debian packages
(the install step would miss it), if the list has a key that no package.xml uses (dead
entry), or if a listed Debian package is not installed. With --junit FILE it also writes
a JUnit result so that `make test` counts each check.
"""
import argparse
import glob
import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from xml.sax.saxutils import escape

DEP_TAGS = ('depend', 'build_depend', 'build_export_depend', 'exec_depend', 'test_depend',
            'buildtool_depend', 'doc_depend')


def read_list(path):
    keys = {}
    for line in open(path):
        line = line.split('#', 1)[0].strip()
        if not line:
            continue
        key, _, pkgs = line.partition(':')
        keys.setdefault(key.strip(), []).extend(pkgs.split())
    return keys


def read_package_xmls(root):
    names, deps = set(), {}
    for path in sorted(glob.glob(os.path.join(root, 'src', '*', 'package.xml'))):
        tree = ET.parse(path).getroot()
        names.add(tree.findtext('name'))
        for tag in DEP_TAGS:
            for dep in tree.iter(tag):
                deps.setdefault(dep.text.strip(), set()).add(os.path.relpath(path, root))
    return names, deps


def installed(pkgs):
    out = subprocess.run(['dpkg-query', '-W', '-f=${Package} ${Status}\n'] + pkgs,
                         capture_output=True, text=True).stdout
    return {l.split()[0] for l in out.splitlines() if l.endswith('install ok installed')}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--junit')
    args = ap.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    listed = read_list(os.path.join(root, 'deps', 'debian-packages.txt'))
    own, deps = read_package_xmls(root)
    external = {k: v for k, v in deps.items() if k not in own}

    checks = []
    missing = sorted(k for k in external if k not in listed)
    checks.append(('every package.xml dependency is listed',
                   ['%s (used by %s)' % (k, ', '.join(sorted(external[k]))) for k in missing]))
    unused = sorted(k for k in listed if k != '-' and k not in external)
    checks.append(('every listed key is used by a package.xml', unused))
    pkgs = sorted({p for ps in listed.values() for p in ps})
    have = installed(pkgs)
    checks.append(('every listed Debian package is installed', [p for p in pkgs if p not in have]))

    failed = 0
    for name, problems in checks:
        print('check_deps: %s: %s' % (name, 'ok' if not problems else 'FAILED: ' + '; '.join(problems)))
        failed += bool(problems)
    if args.junit:
        os.makedirs(os.path.dirname(args.junit), exist_ok=True)
        with open(args.junit, 'w') as f:
            f.write('<?xml version="1.0"?>\n<testsuite name="check_deps" tests="%d" failures="%d">\n'
                    % (len(checks), failed))
            for name, problems in checks:
                f.write('  <testcase classname="check_deps" name="%s">' % escape(name))
                if problems:
                    f.write('<failure message="%s"/>' % escape('; '.join(problems), {'"': '&quot;'}))
                f.write('</testcase>\n')
            f.write('</testsuite>\n')
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
